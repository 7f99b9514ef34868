<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 21: fruit market. Front row 3 tangerines (orange) + an orange; row 2 quinces big yellow, small yellow, small green + orange loquat; row 3 starfruit yellow, starfruit green, yellow pomelo. TWO BROWN BASKETS front left (12, holding a tangerine 15 and a small yellow quince 16) and front right (13, empty); green basket at the back (14) holding an orange 17. -->
<semantic_map frame="robot">
  <object id="1" name="tangerine" color="orange" shape="sphere" x="0.300" y="0.200" z="0.6600" size="0.070"/>
  <object id="2" name="tangerine" color="orange" shape="sphere" x="0.300" y="0.060" z="0.6600" size="0.070"/>
  <object id="3" name="tangerine" color="orange" shape="sphere" x="0.300" y="-0.080" z="0.6600" size="0.070"/>
  <object id="4" name="orange" color="orange" shape="sphere" x="0.300" y="-0.230" z="0.6675" size="0.085"/>
  <object id="5" name="quince" color="yellow" shape="sphere" x="0.450" y="0.220" z="0.6800" size="0.110"/>
  <object id="6" name="quince" color="yellow" shape="sphere" x="0.450" y="0.080" z="0.6625" size="0.075"/>
  <object id="7" name="quince" color="green" shape="sphere" x="0.450" y="-0.060" z="0.6625" size="0.075"/>
  <object id="8" name="loquat" color="orange" shape="sphere" x="0.450" y="-0.200" z="0.6500" size="0.050"/>
  <object id="9" name="starfruit" color="yellow" shape="box" x="0.600" y="0.150" z="0.6750" size="0.100"/>
  <object id="10" name="starfruit" color="green" shape="box" x="0.600" y="0.000" z="0.6750" size="0.100"/>
  <object id="11" name="pomelo" color="yellow" shape="sphere" x="0.600" y="-0.180" z="0.7000" size="0.150"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.380" y="0.560" z="0.6500" size="0.300"/>
  <object id="13" name="basket" color="brown" shape="box" x="0.380" y="-0.560" z="0.6500" size="0.300"/>
  <object id="14" name="basket" color="green" shape="box" x="0.800" y="0.020" z="0.6500" size="0.300"/>
  <object id="15" name="tangerine" color="orange" shape="sphere" x="0.350" y="0.520" z="0.6600" size="0.070"/>
  <object id="16" name="quince" color="yellow" shape="sphere" x="0.420" y="0.600" z="0.6625" size="0.075"/>
  <object id="17" name="orange" color="orange" shape="sphere" x="0.800" y="0.050" z="0.6675" size="0.085"/>
</semantic_map>
