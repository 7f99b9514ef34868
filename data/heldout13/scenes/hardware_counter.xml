<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="clamp" color="blue" shape="irregular" x="0.320" y="0.210" z="0.675" size="0.100"/>
  <object id="2" name="clamp" color="orange" shape="irregular" x="0.320" y="0.070" z="0.675" size="0.100"/>
  <object id="3" name="clamp" color="blue" shape="irregular" x="0.320" y="-0.070" z="0.675" size="0.100"/>
  <object id="4" name="clamp" color="orange" shape="irregular" x="0.320" y="-0.210" z="0.675" size="0.100"/>
  <object id="5" name="bolt" color="silver" shape="cylinder" x="0.460" y="0.200" z="0.670" size="0.090"/>
  <object id="6" name="bolt" color="silver" shape="cylinder" x="0.460" y="0.060" z="0.650" size="0.050"/>
  <object id="7" name="bolt" color="black" shape="cylinder" x="0.460" y="-0.080" z="0.650" size="0.050"/>
  <object id="8" name="file" color="grey" shape="box" x="0.460" y="-0.220" z="0.725" size="0.200"/>
  <object id="9" name="hinge" color="silver" shape="box" x="0.600" y="0.150" z="0.665" size="0.080"/>
  <object id="10" name="hinge" color="silver" shape="box" x="0.600" y="0.000" z="0.665" size="0.080"/>
  <object id="11" name="hinge" color="black" shape="box" x="0.600" y="-0.150" z="0.665" size="0.080"/>
  <object id="12" name="box" color="red" shape="box" x="0.360" y="0.470" z="0.650" size="0.260"/>
  <object id="13" name="box" color="blue" shape="box" x="0.360" y="-0.470" z="0.650" size="0.260"/>
  <object id="14" name="tray" color="grey" shape="box" x="0.790" y="0.250" z="0.650" size="0.280"/>
  <object id="15" name="bucket" color="blue" shape="cylinder" x="0.790" y="-0.300" z="0.650" size="0.240"/>
  <object id="16" name="hinge" color="black" shape="box" x="0.780" y="0.270" z="0.665" size="0.080"/>
</semantic_map>
