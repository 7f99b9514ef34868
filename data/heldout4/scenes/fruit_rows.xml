<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.330" y="0.200" z="0.657" size="0.065"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.330" y="0.070" z="0.670" size="0.090"/>
  <object id="3" name="apple" color="green" shape="sphere" x="0.330" y="-0.060" z="0.657" size="0.065"/>
  <object id="4" name="apple" color="red" shape="sphere" x="0.330" y="-0.190" z="0.657" size="0.065"/>
  <object id="5" name="lemon" color="yellow" shape="sphere" x="0.470" y="0.180" z="0.657" size="0.065"/>
  <object id="6" name="lemon" color="yellow" shape="sphere" x="0.470" y="0.040" z="0.657" size="0.065"/>
  <object id="7" name="lemon" color="yellow" shape="sphere" x="0.470" y="-0.100" z="0.667" size="0.085"/>
  <object id="8" name="banana" color="yellow" shape="cylinder" x="0.610" y="-0.180" z="0.720" size="0.190"/>
  <object id="9" name="tomato" color="red" shape="sphere" x="0.600" y="0.120" z="0.660" size="0.070"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.420" y="0.470" z="0.650" size="0.280"/>
  <object id="11" name="basket" color="green" shape="box" x="0.360" y="-0.470" z="0.650" size="0.280"/>
  <object id="12" name="box" color="white" shape="box" x="0.770" y="0.020" z="0.650" size="0.240"/>
  <object id="13" name="peach" color="orange" shape="sphere" x="0.430" y="0.490" z="0.655" size="0.060"/>
  <object id="14" name="lemon" color="yellow" shape="sphere" x="0.760" y="0.050" z="0.657" size="0.065"/>
</semantic_map>
