<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 17: market stall: front row of 5 chilies, nectarines/guavas, plantains/lettuce/artichoke, cauliflower and ginger at the back; brown basket left, white basket right, red bowl back right with a chili inside -->
<semantic_map frame="robot">
  <object id="1" name="chili" color="red" shape="cylinder" x="0.300" y="0.240" z="0.6600" size="0.070"/>
  <object id="2" name="chili" color="green" shape="cylinder" x="0.300" y="0.120" z="0.6600" size="0.070"/>
  <object id="3" name="chili" color="red" shape="cylinder" x="0.300" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="chili" color="red" shape="cylinder" x="0.300" y="-0.120" z="0.6600" size="0.070"/>
  <object id="5" name="chili" color="yellow" shape="cylinder" x="0.300" y="-0.240" z="0.6600" size="0.070"/>
  <object id="6" name="nectarine" color="red" shape="sphere" x="0.450" y="0.240" z="0.6675" size="0.085"/>
  <object id="7" name="nectarine" color="red" shape="sphere" x="0.450" y="0.120" z="0.6550" size="0.060"/>
  <object id="8" name="nectarine" color="yellow" shape="sphere" x="0.450" y="0.000" z="0.6550" size="0.060"/>
  <object id="9" name="guava" color="green" shape="sphere" x="0.450" y="-0.130" z="0.6625" size="0.075"/>
  <object id="10" name="guava" color="green" shape="sphere" x="0.450" y="-0.260" z="0.6625" size="0.075"/>
  <object id="11" name="plantain" color="yellow" shape="cylinder" x="0.600" y="0.220" z="0.7250" size="0.200"/>
  <object id="12" name="plantain" color="green" shape="cylinder" x="0.600" y="0.000" z="0.7250" size="0.200"/>
  <object id="13" name="lettuce" color="green" shape="sphere" x="0.600" y="-0.200" z="0.7150" size="0.180"/>
  <object id="14" name="artichoke" color="green" shape="sphere" x="0.600" y="-0.380" z="0.6750" size="0.100"/>
  <object id="15" name="cauliflower" color="white" shape="sphere" x="0.790" y="0.260" z="0.7050" size="0.160"/>
  <object id="16" name="ginger" color="brown" shape="box" x="0.790" y="0.060" z="0.6700" size="0.090"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.400" y="0.560" z="0.6500" size="0.280"/>
  <object id="18" name="basket" color="white" shape="box" x="0.400" y="-0.560" z="0.6500" size="0.280"/>
  <object id="19" name="bowl" color="red" shape="cylinder" x="0.820" y="-0.180" z="0.6500" size="0.220"/>
  <object id="20" name="chili" color="red" shape="cylinder" x="0.810" y="-0.160" z="0.6600" size="0.070"/>
</semantic_map>
