<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="plum" color="purple" shape="sphere" x="0.280" y="0.300" z="0.6525" size="0.055"/>
  <object id="2" name="plum" color="purple" shape="sphere" x="0.280" y="0.150" z="0.6525" size="0.055"/>
  <object id="3" name="plum" color="red" shape="sphere" x="0.280" y="0.000" z="0.6525" size="0.055"/>
  <object id="4" name="plum" color="purple" shape="sphere" x="0.280" y="-0.170" z="0.6525" size="0.055"/>
  <object id="5" name="avocado" color="green" shape="ellipsoid" x="0.460" y="0.220" z="0.6800" size="0.110"/>
  <object id="6" name="avocado" color="green" shape="ellipsoid" x="0.460" y="0.060" z="0.6650" size="0.080"/>
  <object id="7" name="lemon" color="yellow" shape="ellipsoid" x="0.460" y="-0.120" z="0.6600" size="0.070"/>
  <object id="8" name="lime" color="green" shape="sphere" x="0.460" y="-0.280" z="0.6550" size="0.060"/>
  <object id="9" name="lime" color="green" shape="sphere" x="0.700" y="0.400" z="0.6550" size="0.060"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.320" y="0.580" z="0.6500" size="0.260"/>
  <object id="11" name="box" color="orange" shape="box" x="0.320" y="-0.580" z="0.6500" size="0.260"/>
  <object id="12" name="tray" color="grey" shape="box" x="0.700" y="0.400" z="0.6500" size="0.280"/>
  <object id="13" name="bin" color="black" shape="cylinder" x="0.700" y="-0.400" z="0.6500" size="0.280"/>
</semantic_map>
