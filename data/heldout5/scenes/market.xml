<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="kiwi" color="brown" shape="sphere" x="0.280" y="0.300" z="0.6550" size="0.060"/>
  <object id="2" name="kiwi" color="brown" shape="sphere" x="0.280" y="0.150" z="0.6550" size="0.060"/>
  <object id="3" name="kiwi" color="brown" shape="sphere" x="0.280" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="lime" color="green" shape="sphere" x="0.280" y="-0.150" z="0.6530" size="0.056"/>
  <object id="5" name="lime" color="green" shape="sphere" x="0.280" y="-0.300" z="0.6530" size="0.056"/>
  <object id="6" name="lemon" color="yellow" shape="sphere" x="0.400" y="0.300" z="0.6600" size="0.070"/>
  <object id="7" name="orange" color="orange" shape="sphere" x="0.400" y="0.150" z="0.6650" size="0.080"/>
  <object id="8" name="mango" color="orange" shape="sphere" x="0.400" y="0.000" z="0.6800" size="0.110"/>
  <object id="9" name="mango" color="green" shape="sphere" x="0.400" y="-0.150" z="0.6800" size="0.110"/>
  <object id="10" name="peach" color="pink" shape="sphere" x="0.400" y="-0.300" z="0.6650" size="0.080"/>
  <object id="11" name="grapes" color="purple" shape="cluster" x="0.520" y="0.200" z="0.6900" size="0.130"/>
  <object id="12" name="grapes" color="green" shape="cluster" x="0.520" y="-0.020" z="0.6900" size="0.130"/>
  <object id="13" name="apple" color="red" shape="sphere" x="0.520" y="-0.250" z="0.6650" size="0.080"/>
  <object id="14" name="basket" color="orange" shape="box" x="0.320" y="0.580" z="0.6500" size="0.300"/>
  <object id="15" name="box" color="brown" shape="box" x="0.320" y="-0.580" z="0.6500" size="0.300"/>
  <object id="16" name="tray" color="green" shape="box" x="0.720" y="0.000" z="0.6500" size="0.340"/>
</semantic_map>
