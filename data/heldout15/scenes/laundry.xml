<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="sock" color="white" shape="box" x="0.320" y="0.200" z="0.680" size="0.110"/>
  <object id="2" name="sock" color="black" shape="box" x="0.320" y="0.080" z="0.680" size="0.110"/>
  <object id="3" name="sock" color="white" shape="box" x="0.320" y="-0.040" z="0.680" size="0.110"/>
  <object id="4" name="sock" color="blue" shape="box" x="0.320" y="-0.160" z="0.680" size="0.110"/>
  <object id="5" name="sock" color="grey" shape="box" x="0.320" y="-0.280" z="0.680" size="0.110"/>
  <object id="6" name="towel" color="green" shape="box" x="0.480" y="0.200" z="0.750" size="0.250"/>
  <object id="7" name="towel" color="green" shape="box" x="0.480" y="-0.010" z="0.700" size="0.150"/>
  <object id="8" name="towel" color="white" shape="box" x="0.480" y="-0.200" z="0.700" size="0.150"/>
  <object id="9" name="peg" color="red" shape="box" x="0.630" y="0.160" z="0.655" size="0.060"/>
  <object id="10" name="peg" color="yellow" shape="box" x="0.630" y="0.060" z="0.655" size="0.060"/>
  <object id="11" name="peg" color="red" shape="box" x="0.630" y="-0.040" z="0.655" size="0.060"/>
  <object id="12" name="peg" color="blue" shape="box" x="0.630" y="-0.140" z="0.655" size="0.060"/>
  <object id="13" name="hanger" color="black" shape="box" x="0.660" y="-0.300" z="0.765" size="0.280"/>
  <object id="14" name="basket" color="white" shape="box" x="0.400" y="0.500" z="0.650" size="0.320"/>
  <object id="15" name="bucket" color="green" shape="cylinder" x="0.400" y="-0.520" z="0.650" size="0.260"/>
  <object id="16" name="basket" color="blue" shape="box" x="0.800" y="0.260" z="0.650" size="0.260"/>
  <object id="17" name="sock" color="black" shape="box" x="0.790" y="0.280" z="0.680" size="0.110"/>
  <object id="18" name="peg" color="yellow" shape="box" x="0.760" y="0.220" z="0.655" size="0.060"/>
</semantic_map>
