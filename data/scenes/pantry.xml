<?xml version="1.0" encoding="utf-8"?>
<!-- Pantry (English values, names as a plural noun where one says them so: "grapes",
     "cherries"): purple and green grapes in front, cherries, a row of three cups (pink big,
     red big, pink small: look-alike colours), an orange and a yellow mango; a green basket
     (left), a white box (right), a blue tray (back left) and a red bowl (back right) - the
     tray and the bowl both at the back - and a lemon in the bowl.
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="grapes"   color="purple" shape="cluster"  x="0.300" y="0.200"  z="0.6900" size="0.130"/>
  <object id="2"  name="grapes"   color="green"  shape="cluster"  x="0.300" y="-0.050" z="0.6900" size="0.130"/>
  <object id="3"  name="cherries" color="red"    shape="sphere"   x="0.300" y="-0.250" z="0.6450" size="0.040"/>
  <object id="4"  name="cup"      color="pink"   shape="cylinder" x="0.450" y="0.200"  z="0.6725" size="0.095"/>
  <object id="5"  name="cup"      color="red"    shape="cylinder" x="0.450" y="0.000"  z="0.6725" size="0.095"/>
  <object id="6"  name="cup"      color="pink"   shape="cylinder" x="0.450" y="-0.200" z="0.6600" size="0.070"/>
  <object id="7"  name="orange"   color="orange" shape="sphere"   x="0.580" y="0.100"  z="0.6650" size="0.080"/>
  <object id="8"  name="mango"    color="yellow" shape="sphere"   x="0.580" y="-0.100" z="0.6800" size="0.110"/>
  <object id="9"  name="basket"   color="green"  shape="box"      x="0.320" y="0.560"  z="0.6500" size="0.280"/>
  <object id="10" name="box"      color="white"  shape="box"      x="0.320" y="-0.560" z="0.6500" size="0.280"/>
  <object id="11" name="tray"     color="blue"   shape="box"      x="0.740" y="0.250"  z="0.6500" size="0.300"/>
  <object id="12" name="bowl"     color="red"    shape="cylinder" x="0.740" y="-0.260" z="0.6500" size="0.180"/>
  <object id="13" name="lemon"    color="yellow" shape="sphere"   x="0.740" y="-0.260" z="0.6600" size="0.070"/>
</semantic_map>
