<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="duck" color="yellow" shape="sphere" x="0.300" y="0.150" z="0.665" size="0.080"/>
  <object id="2" name="duck" color="yellow" shape="sphere" x="0.300" y="0.030" z="0.665" size="0.080"/>
  <object id="3" name="duck" color="pink" shape="sphere" x="0.300" y="-0.090" z="0.665" size="0.080"/>
  <object id="4" name="duck" color="yellow" shape="sphere" x="0.300" y="-0.210" z="0.665" size="0.080"/>
  <object id="5" name="bear" color="brown" shape="box" x="0.450" y="0.200" z="0.725" size="0.200"/>
  <object id="6" name="bear" color="brown" shape="box" x="0.450" y="0.020" z="0.690" size="0.130"/>
  <object id="7" name="bear" color="white" shape="box" x="0.450" y="-0.140" z="0.690" size="0.130"/>
  <object id="8" name="yoyo" color="red" shape="cylinder" x="0.600" y="0.180" z="0.655" size="0.060"/>
  <object id="9" name="yoyo" color="blue" shape="cylinder" x="0.600" y="0.070" z="0.655" size="0.060"/>
  <object id="10" name="rocket" color="silver" shape="cylinder" x="0.600" y="-0.070" z="0.715" size="0.180"/>
  <object id="11" name="drum" color="red" shape="cylinder" x="0.600" y="-0.240" z="0.685" size="0.120"/>
  <object id="12" name="box" color="yellow" shape="box" x="0.400" y="0.470" z="0.650" size="0.280"/>
  <object id="13" name="box" color="green" shape="box" x="0.400" y="-0.480" z="0.650" size="0.280"/>
  <object id="14" name="tray" color="grey" shape="box" x="0.780" y="-0.060" z="0.650" size="0.280"/>
  <object id="15" name="duck" color="yellow" shape="sphere" x="0.760" y="-0.030" z="0.665" size="0.080"/>
  <object id="16" name="yoyo" color="blue" shape="cylinder" x="0.800" y="-0.110" z="0.655" size="0.060"/>
</semantic_map>
