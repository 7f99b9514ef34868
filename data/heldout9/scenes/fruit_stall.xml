<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 9: Crowded fruit stall, 17 objects on the table: front row figs (purple, purple, green, purple) and 2 dates; row 2 limes x2, a lemon, 2 persimmons, an orange; row 3 melons (big green, small green, small yellow) and a pomegranate. Brown basket (left), brown box (right), orange bowl (back) with a lime inside (20). -->
<semantic_map frame="robot">
  <object id="1" name="fig" color="purple" shape="sphere" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="fig" color="purple" shape="sphere" x="0.300" y="0.135" z="0.6500" size="0.050"/>
  <object id="3" name="fig" color="green" shape="sphere" x="0.300" y="0.020" z="0.6500" size="0.050"/>
  <object id="4" name="fig" color="purple" shape="sphere" x="0.300" y="-0.090" z="0.6500" size="0.050"/>
  <object id="5" name="date" color="brown" shape="ellipsoid" x="0.300" y="-0.200" z="0.6450" size="0.040"/>
  <object id="6" name="date" color="brown" shape="ellipsoid" x="0.300" y="-0.300" z="0.6450" size="0.040"/>
  <object id="7" name="lime" color="green" shape="sphere" x="0.450" y="0.250" z="0.6550" size="0.060"/>
  <object id="8" name="lime" color="green" shape="sphere" x="0.450" y="0.130" z="0.6550" size="0.060"/>
  <object id="9" name="lemon" color="yellow" shape="ellipsoid" x="0.450" y="0.010" z="0.6600" size="0.070"/>
  <object id="10" name="persimmon" color="orange" shape="sphere" x="0.450" y="-0.110" z="0.6650" size="0.080"/>
  <object id="11" name="persimmon" color="orange" shape="sphere" x="0.450" y="-0.230" z="0.6650" size="0.080"/>
  <object id="12" name="orange" color="orange" shape="sphere" x="0.450" y="-0.350" z="0.6675" size="0.085"/>
  <object id="13" name="melon" color="green" shape="sphere" x="0.620" y="0.200" z="0.7250" size="0.200"/>
  <object id="14" name="melon" color="green" shape="sphere" x="0.620" y="0.010" z="0.7000" size="0.150"/>
  <object id="15" name="melon" color="yellow" shape="sphere" x="0.620" y="-0.170" z="0.7000" size="0.150"/>
  <object id="16" name="pomegranate" color="red" shape="sphere" x="0.620" y="-0.340" z="0.6750" size="0.100"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.380" y="0.600" z="0.6500" size="0.260"/>
  <object id="18" name="box" color="brown" shape="box" x="0.380" y="-0.600" z="0.6500" size="0.260"/>
  <object id="19" name="bowl" color="orange" shape="cylinder" x="0.810" y="0.200" z="0.6500" size="0.240"/>
  <object id="20" name="lime" color="green" shape="sphere" x="0.800" y="0.210" z="0.6550" size="0.060"/>
</semantic_map>
