<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 19: children's toy room: front row 5 blocks red/blue/red/yellow/red; row 2 cars red big, red small, green small + big pink doll; row 3 dolls pink small, yellow small, balls blue big, blue small, red small. blue bucket (left), red bucket (right), white box (back) holding a green block 18 and a small blue car 19 -->
<semantic_map frame="robot">
  <object id="1" name="block" color="red" shape="cube" x="0.310" y="0.250" z="0.6500" size="0.050"/>
  <object id="2" name="block" color="blue" shape="cube" x="0.310" y="0.150" z="0.6500" size="0.050"/>
  <object id="3" name="block" color="red" shape="cube" x="0.310" y="0.050" z="0.6500" size="0.050"/>
  <object id="4" name="block" color="yellow" shape="cube" x="0.310" y="-0.050" z="0.6500" size="0.050"/>
  <object id="5" name="block" color="red" shape="cube" x="0.310" y="-0.150" z="0.6500" size="0.050"/>
  <object id="6" name="car" color="red" shape="box" x="0.460" y="0.250" z="0.7050" size="0.160"/>
  <object id="7" name="car" color="red" shape="box" x="0.460" y="0.090" z="0.6750" size="0.100"/>
  <object id="8" name="car" color="green" shape="box" x="0.460" y="-0.050" z="0.6750" size="0.100"/>
  <object id="9" name="doll" color="pink" shape="box" x="0.460" y="-0.200" z="0.7550" size="0.260"/>
  <object id="10" name="doll" color="pink" shape="box" x="0.620" y="0.220" z="0.7100" size="0.170"/>
  <object id="11" name="doll" color="yellow" shape="box" x="0.620" y="0.060" z="0.7100" size="0.170"/>
  <object id="12" name="ball" color="blue" shape="sphere" x="0.620" y="-0.100" z="0.7000" size="0.150"/>
  <object id="13" name="ball" color="blue" shape="sphere" x="0.620" y="-0.230" z="0.6600" size="0.070"/>
  <object id="14" name="ball" color="red" shape="sphere" x="0.620" y="-0.340" z="0.6600" size="0.070"/>
  <object id="15" name="bucket" color="blue" shape="cylinder" x="0.400" y="0.560" z="0.6500" size="0.260"/>
  <object id="16" name="bucket" color="red" shape="cylinder" x="0.410" y="-0.570" z="0.6500" size="0.260"/>
  <object id="17" name="box" color="white" shape="box" x="0.850" y="0.050" z="0.6500" size="0.320"/>
  <object id="18" name="block" color="green" shape="cube" x="0.830" y="0.080" z="0.6500" size="0.050"/>
  <object id="19" name="car" color="blue" shape="box" x="0.880" y="0.000" z="0.6750" size="0.100"/>
</semantic_map>
