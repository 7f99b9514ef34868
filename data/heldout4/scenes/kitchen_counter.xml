<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.320" y="0.190" z="0.665" size="0.080"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.320" y="0.050" z="0.665" size="0.080"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.320" y="-0.090" z="0.665" size="0.080"/>
  <object id="4" name="can" color="red" shape="cylinder" x="0.460" y="0.180" z="0.660" size="0.070"/>
  <object id="5" name="can" color="silver" shape="cylinder" x="0.460" y="0.040" z="0.660" size="0.070"/>
  <object id="6" name="can" color="silver" shape="cylinder" x="0.460" y="-0.100" z="0.660" size="0.070"/>
  <object id="7" name="bottle" color="green" shape="cylinder" x="0.600" y="0.150" z="0.725" size="0.200"/>
  <object id="8" name="bottle" color="green" shape="cylinder" x="0.600" y="-0.020" z="0.695" size="0.140"/>
  <object id="9" name="egg" color="white" shape="ellipsoid" x="0.300" y="-0.240" z="0.652" size="0.055"/>
  <object id="10" name="egg" color="white" shape="ellipsoid" x="0.400" y="-0.250" z="0.652" size="0.055"/>
  <object id="11" name="egg" color="brown" shape="ellipsoid" x="0.500" y="-0.260" z="0.652" size="0.055"/>
  <object id="12" name="tray" color="black" shape="box" x="0.420" y="-0.480" z="0.650" size="0.300"/>
  <object id="13" name="bowl" color="white" shape="cylinder" x="0.400" y="0.460" z="0.650" size="0.240"/>
  <object id="14" name="bucket" color="blue" shape="cylinder" x="0.780" y="0.020" z="0.650" size="0.240"/>
  <object id="15" name="egg" color="white" shape="ellipsoid" x="0.410" y="0.470" z="0.652" size="0.055"/>
  <object id="16" name="can" color="red" shape="cylinder" x="0.770" y="0.050" z="0.660" size="0.070"/>
</semantic_map>
