<?xml version="1.0" encoding="utf-8"?>
<!-- Look-alike colours and names (issue 9 §1): teal and turquoise cups, scarlet and crimson
     cups, a lime (the fruit) beside a lime-coloured ball, a navy and a blue can, an orange,
     two kiwis (one in the bowl), three kinds of container. -->
<semantic_map frame="robot">
  <object id="1" name="cup" color="teal" shape="cylinder" x="0.300" y="0.200" z="0.6650" size="0.080"/>
  <object id="2" name="cup" color="turquoise" shape="cylinder" x="0.300" y="0.000" z="0.6650" size="0.080"/>
  <object id="3" name="cup" color="scarlet" shape="cylinder" x="0.300" y="-0.200" z="0.6650" size="0.080"/>
  <object id="4" name="cup" color="crimson" shape="cylinder" x="0.450" y="0.200" z="0.6650" size="0.080"/>
  <object id="5" name="lime" color="green" shape="sphere" x="0.450" y="0.000" z="0.6500" size="0.050"/>
  <object id="6" name="ball" color="lime" shape="sphere" x="0.450" y="-0.200" z="0.6600" size="0.070"/>
  <object id="7" name="can" color="navy" shape="cylinder" x="0.600" y="0.200" z="0.6750" size="0.100"/>
  <object id="8" name="can" color="blue" shape="cylinder" x="0.600" y="0.000" z="0.6750" size="0.100"/>
  <object id="9" name="orange" color="orange" shape="sphere" x="0.600" y="-0.200" z="0.6650" size="0.080"/>
  <object id="10" name="kiwi" color="brown" shape="sphere" x="0.800" y="0.020" z="0.6600" size="0.060"/>
  <object id="11" name="kiwi" color="brown" shape="sphere" x="0.300" y="0.360" z="0.6550" size="0.060"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.420" y="0.520" z="0.6500" size="0.240"/>
  <object id="13" name="box" color="white" shape="box" x="0.420" y="-0.520" z="0.6500" size="0.240"/>
  <object id="14" name="bowl" color="orange" shape="cylinder" x="0.800" y="0.000" z="0.6500" size="0.200"/>
</semantic_map>
