<?xml version="1.0" encoding="utf-8"?>
<!-- Rows of same-kind objects and three containers with look-alike colours and names (issue 9
     §1): a front row of three red apples, a back row of two green apples and an orange (the
     fruit), a brown basket on the left, a green basket on the right, an orange box at the back.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="apple"  color="red"    shape="sphere" x="0.350" y="0.150"  z="0.658" size="0.070"/>
  <object id="2" name="apple"  color="red"    shape="sphere" x="0.350" y="0.050"  z="0.658" size="0.070"/>
  <object id="3" name="apple"  color="red"    shape="sphere" x="0.350" y="-0.050" z="0.658" size="0.070"/>
  <object id="4" name="apple"  color="green"  shape="sphere" x="0.500" y="0.150"  z="0.658" size="0.070"/>
  <object id="5" name="apple"  color="green"  shape="sphere" x="0.500" y="0.050"  z="0.670" size="0.090"/>
  <object id="6" name="orange" color="orange" shape="sphere" x="0.500" y="-0.050" z="0.665" size="0.080"/>
  <object id="7" name="basket" color="brown"  shape="box"    x="0.420" y="0.450"  z="0.650" size="0.300"/>
  <object id="8" name="basket" color="green"  shape="box"    x="0.420" y="-0.450" z="0.650" size="0.300"/>
  <object id="9" name="box"    color="orange" shape="box"    x="0.750" y="0.000"  z="0.650" size="0.200"/>
</semantic_map>
