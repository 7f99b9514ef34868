<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 47: a loading table in front of the kiln (10 loose) -->
<semantic_map frame="robot">
  <object id="1" name="mug" color="green" shape="cylinder" x="0.300" y="0.230" z="0.6650" size="0.080"/>
  <object id="2" name="mug" color="green" shape="cylinder" x="0.300" y="0.115" z="0.6650" size="0.080"/>
  <object id="3" name="mug" color="white" shape="cylinder" x="0.300" y="0.005" z="0.6650" size="0.080"/>
  <object id="4" name="mug" color="green" shape="cylinder" x="0.300" y="-0.115" z="0.6650" size="0.080"/>
  <object id="5" name="mug" color="black" shape="cylinder" x="0.300" y="-0.225" z="0.6650" size="0.080"/>
  <object id="6" name="vase" color="blue" shape="cylinder" x="0.455" y="0.150" z="0.6950" size="0.140"/>
  <object id="7" name="vase" color="blue" shape="cylinder" x="0.455" y="0.010" z="0.6700" size="0.090"/>
  <object id="8" name="vase" color="white" shape="cylinder" x="0.455" y="-0.130" z="0.6700" size="0.090"/>
  <object id="9" name="plate" color="white" shape="cylinder" x="0.610" y="0.120" z="0.7050" size="0.160"/>
  <object id="10" name="plate" color="blue" shape="cylinder" x="0.610" y="-0.090" z="0.7050" size="0.160"/>
  <object id="11" name="tray" color="red" shape="box" x="0.330" y="-0.475" z="0.6500" size="0.240"/>
  <object id="12" name="tray" color="red" shape="box" x="0.705" y="-0.470" z="0.6500" size="0.240"/>
  <object id="13" name="bin" color="black" shape="box" x="0.560" y="0.480" z="0.6500" size="0.260"/>
  <object id="14" name="mug" color="green" shape="cylinder" x="0.540" y="0.455" z="0.6650" size="0.080"/>
  <object id="15" name="vase" color="white" shape="cylinder" x="0.585" y="0.505" z="0.6700" size="0.090"/>
</semantic_map>
