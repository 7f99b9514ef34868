<?xml version="1.0" encoding="utf-8"?>
<!-- Toy table (not fruit): four balls (a big red one, a small red one, two small blue ones),
     three cubes (one green, two yellow), a white cup, and two boxes both on the left side, one
     near the robot and one far from it. A blue bottle lies in the near box. Tests non-fruit names,
     destinations told apart by front/back (near/far) only, and "the left box" being ambiguous
     (both boxes are on the left at the same y).
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="ball"   color="red"    shape="sphere"   x="0.380" y="0.020"  z="0.675" size="0.100"/>
  <object id="2"  name="ball"   color="red"    shape="sphere"   x="0.500" y="-0.120" z="0.655" size="0.060"/>
  <object id="3"  name="ball"   color="blue"   shape="sphere"   x="0.360" y="-0.240" z="0.655" size="0.060"/>
  <object id="4"  name="ball"   color="blue"   shape="sphere"   x="0.580" y="0.080"  z="0.655" size="0.060"/>
  <object id="5"  name="cube"   color="green"  shape="box"      x="0.460" y="0.180"  z="0.650" size="0.050"/>
  <object id="6"  name="cube"   color="yellow" shape="box"      x="0.620" y="-0.060" z="0.650" size="0.050"/>
  <object id="7"  name="cube"   color="yellow" shape="box"      x="0.300" y="0.200"  z="0.650" size="0.050"/>
  <object id="8"  name="cup"    color="white"  shape="cylinder" x="0.660" y="0.240"  z="0.670" size="0.090"/>
  <object id="9"  name="box"    color="brown"  shape="box"      x="0.280" y="0.450"  z="0.680" size="0.260"/>
  <object id="10" name="box"    color="brown"  shape="box"      x="0.720" y="0.450"  z="0.680" size="0.260"/>
  <object id="11" name="bottle" color="blue"   shape="cylinder" x="0.280" y="0.440"  z="0.700" size="0.120"/>
</semantic_map>
