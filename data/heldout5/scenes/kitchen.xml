<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.300" y="0.220" z="0.6725" size="0.095"/>
  <object id="2" name="cup" color="pink" shape="cylinder" x="0.300" y="0.000" z="0.6725" size="0.095"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.300" y="-0.220" z="0.6600" size="0.070"/>
  <object id="4" name="can" color="yellow" shape="cylinder" x="0.460" y="0.270" z="0.6625" size="0.075"/>
  <object id="5" name="can" color="orange" shape="cylinder" x="0.460" y="0.090" z="0.6625" size="0.075"/>
  <object id="6" name="can" color="yellow" shape="cylinder" x="0.460" y="-0.090" z="0.6625" size="0.075"/>
  <object id="7" name="can" color="red" shape="cylinder" x="0.460" y="-0.270" z="0.6625" size="0.075"/>
  <object id="8" name="cup" color="pink" shape="cylinder" x="0.600" y="0.150" z="0.6600" size="0.070"/>
  <object id="9" name="bottle" color="green" shape="cylinder" x="0.600" y="-0.150" z="0.6850" size="0.120"/>
  <object id="10" name="box" color="orange" shape="box" x="0.320" y="0.550" z="0.6500" size="0.260"/>
  <object id="11" name="tray" color="pink" shape="box" x="0.320" y="-0.550" z="0.6500" size="0.300"/>
  <object id="12" name="bin" color="yellow" shape="cylinder" x="0.720" y="0.000" z="0.6500" size="0.260"/>
</semantic_map>
