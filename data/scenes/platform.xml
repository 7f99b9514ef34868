<?xml version="1.0" encoding="utf-8"?>
<!-- The paper's platform (Section IV-F): a big red apple, two small red apples, two small green
     apples, and a basket on each side. Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="apple"  color="red"   shape="sphere" x="0.450" y="0.000"  z="0.670" size="0.090"/>
  <object id="2" name="apple"  color="red"   shape="sphere" x="0.380" y="0.090"  z="0.658" size="0.065"/>
  <object id="3" name="apple"  color="red"   shape="sphere" x="0.520" y="0.110"  z="0.658" size="0.065"/>
  <object id="4" name="apple"  color="green" shape="sphere" x="0.370" y="-0.100" z="0.658" size="0.065"/>
  <object id="5" name="apple"  color="green" shape="sphere" x="0.510" y="-0.080" z="0.658" size="0.065"/>
  <object id="6" name="basket" color="brown" shape="box"    x="0.420" y="0.400"  z="0.650" size="0.300"/>
  <object id="7" name="basket" color="brown" shape="box"    x="0.420" y="-0.400" z="0.650" size="0.300"/>
</semantic_map>
