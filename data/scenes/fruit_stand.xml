<?xml version="1.0" encoding="utf-8"?>
<!-- Fruit stand: three lemons (one big, two small), three oranges (two big, one small), a yellow
     and a green banana, and a box on each side. A mango already lies in the left box, a peach in
     the right box. Tests other fruit names, "orange" as both a colour and a name, yellow things
     of two names, and "what is in the ... box?".
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="lemon"  color="yellow" shape="sphere"   x="0.400" y="0.180"  z="0.665" size="0.080"/>
  <object id="2"  name="lemon"  color="yellow" shape="sphere"   x="0.330" y="0.060"  z="0.655" size="0.060"/>
  <object id="3"  name="lemon"  color="yellow" shape="sphere"   x="0.560" y="0.120"  z="0.655" size="0.060"/>
  <object id="4"  name="orange" color="orange" shape="sphere"   x="0.450" y="-0.020" z="0.670" size="0.090"/>
  <object id="5"  name="orange" color="orange" shape="sphere"   x="0.380" y="-0.150" z="0.670" size="0.090"/>
  <object id="6"  name="orange" color="orange" shape="sphere"   x="0.600" y="-0.100" z="0.658" size="0.065"/>
  <object id="7"  name="banana" color="yellow" shape="cylinder" x="0.700" y="-0.220" z="0.645" size="0.190"/>
  <object id="8"  name="banana" color="green"  shape="cylinder" x="0.700" y="0.200"  z="0.645" size="0.180"/>
  <object id="9"  name="box"    color="brown"  shape="box"      x="0.420" y="0.420"  z="0.680" size="0.280"/>
  <object id="10" name="box"    color="white"  shape="box"      x="0.420" y="-0.420" z="0.680" size="0.280"/>
  <object id="11" name="mango"  color="yellow" shape="sphere"   x="0.400" y="0.440"  z="0.690" size="0.110"/>
  <object id="12" name="peach"  color="pink"   shape="sphere"   x="0.440" y="-0.400" z="0.680" size="0.075"/>
</semantic_map>
