<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="orange" color="orange" shape="sphere" x="0.340" y="0.160" z="0.670" size="0.090"/>
  <object id="2" name="orange" color="orange" shape="sphere" x="0.340" y="0.020" z="0.657" size="0.065"/>
  <object id="3" name="orange" color="orange" shape="sphere" x="0.340" y="-0.120" z="0.657" size="0.065"/>
  <object id="4" name="cup" color="orange" shape="cylinder" x="0.480" y="0.150" z="0.665" size="0.080"/>
  <object id="5" name="lime" color="green" shape="sphere" x="0.480" y="0.010" z="0.652" size="0.055"/>
  <object id="6" name="lime" color="green" shape="sphere" x="0.480" y="-0.130" z="0.652" size="0.055"/>
  <object id="7" name="plum" color="purple" shape="sphere" x="0.600" y="0.220" z="0.652" size="0.055"/>
  <object id="8" name="plum" color="purple" shape="sphere" x="0.600" y="0.080" z="0.652" size="0.055"/>
  <object id="9" name="apple" color="green" shape="sphere" x="0.300" y="-0.270" z="0.665" size="0.080"/>
  <object id="10" name="basket" color="orange" shape="box" x="0.420" y="0.470" z="0.650" size="0.280"/>
  <object id="11" name="basket" color="green" shape="box" x="0.780" y="0.000" z="0.650" size="0.260"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.420" y="-0.470" z="0.650" size="0.280"/>
  <object id="13" name="lime" color="green" shape="sphere" x="0.430" y="-0.490" z="0.652" size="0.055"/>
  <object id="14" name="orange" color="orange" shape="sphere" x="0.790" y="0.030" z="0.657" size="0.065"/>
</semantic_map>
