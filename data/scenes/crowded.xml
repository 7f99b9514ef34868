<?xml version="1.0" encoding="utf-8"?>
<!-- Crowded table: eight apples (two big red, three small red, one big green, two small green),
     two plums, a lemon, a red can and a blue cube as distractors, and three baskets: left, right
     and one at the back in the middle. An egg lies in the left basket, a banana in the middle
     (back) basket; the right basket is empty. Tests "middle" among three, "back", ties that must
     be asked about ("the front basket": left and right baskets are equally near), red things that
     are not apples, and larger candidate sets.
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="apple"  color="red"    shape="sphere"   x="0.430" y="0.060"  z="0.670" size="0.090"/>
  <object id="2"  name="apple"  color="red"    shape="sphere"   x="0.580" y="-0.140" z="0.670" size="0.090"/>
  <object id="3"  name="apple"  color="red"    shape="sphere"   x="0.320" y="0.140"  z="0.658" size="0.065"/>
  <object id="4"  name="apple"  color="red"    shape="sphere"   x="0.460" y="0.220"  z="0.658" size="0.065"/>
  <object id="5"  name="apple"  color="red"    shape="sphere"   x="0.680" y="0.020"  z="0.658" size="0.065"/>
  <object id="6"  name="apple"  color="green"  shape="sphere"   x="0.460" y="-0.220" z="0.670" size="0.090"/>
  <object id="7"  name="apple"  color="green"  shape="sphere"   x="0.360" y="-0.130" z="0.658" size="0.065"/>
  <object id="8"  name="apple"  color="green"  shape="sphere"   x="0.570" y="0.120"  z="0.658" size="0.065"/>
  <object id="9"  name="plum"   color="purple" shape="sphere"   x="0.300" y="0.020"  z="0.650" size="0.050"/>
  <object id="10" name="plum"   color="purple" shape="sphere"   x="0.560" y="-0.020" z="0.650" size="0.050"/>
  <object id="11" name="lemon"  color="yellow" shape="sphere"   x="0.700" y="-0.160" z="0.660" size="0.070"/>
  <object id="12" name="can"    color="red"    shape="cylinder" x="0.450" y="-0.060" z="0.685" size="0.120"/>
  <object id="13" name="cube"   color="blue"   shape="box"      x="0.680" y="0.220"  z="0.650" size="0.050"/>
  <object id="14" name="basket" color="brown"  shape="box"      x="0.400" y="0.440"  z="0.650" size="0.300"/>
  <object id="15" name="basket" color="brown"  shape="box"      x="0.880" y="0.020"  z="0.650" size="0.300"/>
  <object id="16" name="basket" color="brown"  shape="box"      x="0.400" y="-0.440" z="0.650" size="0.300"/>
  <object id="17" name="egg"    color="white"  shape="sphere"   x="0.410" y="0.450"  z="0.655" size="0.055"/>
  <object id="18" name="banana" color="yellow" shape="cylinder" x="0.880" y="0.050"  z="0.660" size="0.190"/>
</semantic_map>
