<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="can" color="red" shape="cylinder" x="0.320" y="0.250" z="0.6625" size="0.075"/>
  <object id="2" name="can" color="silver" shape="cylinder" x="0.320" y="0.100" z="0.6625" size="0.075"/>
  <object id="3" name="can" color="red" shape="cylinder" x="0.320" y="-0.050" z="0.6625" size="0.075"/>
  <object id="4" name="can" color="orange" shape="cylinder" x="0.320" y="-0.200" z="0.6625" size="0.075"/>
  <object id="5" name="cup" color="white" shape="cylinder" x="0.480" y="0.220" z="0.6725" size="0.095"/>
  <object id="6" name="cup" color="white" shape="cylinder" x="0.480" y="0.050" z="0.6600" size="0.070"/>
  <object id="7" name="cup" color="blue" shape="cylinder" x="0.480" y="-0.120" z="0.6600" size="0.070"/>
  <object id="8" name="orange" color="orange" shape="sphere" x="0.620" y="0.000" z="0.6650" size="0.080"/>
  <object id="9" name="can" color="green" shape="cylinder" x="0.620" y="0.240" z="0.6625" size="0.075"/>
  <object id="10" name="tray" color="black" shape="box" x="0.400" y="-0.560" z="0.6500" size="0.300"/>
</semantic_map>
