<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="tomato" color="red" shape="sphere" x="0.300" y="0.270" z="0.6700" size="0.090"/>
  <object id="2" name="tomato" color="red" shape="sphere" x="0.300" y="0.090" z="0.6550" size="0.060"/>
  <object id="3" name="tomato" color="green" shape="sphere" x="0.300" y="-0.090" z="0.6550" size="0.060"/>
  <object id="4" name="tomato" color="red" shape="sphere" x="0.300" y="-0.270" z="0.6550" size="0.060"/>
  <object id="5" name="pepper" color="red" shape="ellipsoid" x="0.480" y="0.200" z="0.6650" size="0.080"/>
  <object id="6" name="pepper" color="yellow" shape="ellipsoid" x="0.480" y="0.000" z="0.6650" size="0.080"/>
  <object id="7" name="pepper" color="orange" shape="ellipsoid" x="0.480" y="-0.200" z="0.6650" size="0.080"/>
  <object id="8" name="cucumber" color="green" shape="cylinder" x="0.620" y="0.100" z="0.7250" size="0.200"/>
  <object id="9" name="potato" color="brown" shape="ellipsoid" x="0.620" y="-0.120" z="0.6600" size="0.070"/>
  <object id="10" name="basket" color="green" shape="box" x="0.350" y="0.550" z="0.6500" size="0.280"/>
  <object id="11" name="tray" color="red" shape="box" x="0.350" y="-0.550" z="0.6500" size="0.280"/>
</semantic_map>
