<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 23: sushi bar counter. Front row 5 nigiri orange/red/orange/yellow/white (one size); row 2 rolls big black 6 / small black 7 / small green 8 / small green 9; row 3 wasabi dishes green 10 / green 11, cups white 12 / green 13. TWO BLACK TRAYS on the right at the same y, front 14 and back 15; red bowl back left 16 (a wasabi dish 18 inside); brown box front left 17 (a small black roll 19 inside). -->
<semantic_map frame="robot">
  <object id="1" name="nigiri" color="orange" shape="box" x="0.300" y="0.240" z="0.6600" size="0.070"/>
  <object id="2" name="nigiri" color="red" shape="box" x="0.300" y="0.120" z="0.6600" size="0.070"/>
  <object id="3" name="nigiri" color="orange" shape="box" x="0.300" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="nigiri" color="yellow" shape="box" x="0.300" y="-0.120" z="0.6600" size="0.070"/>
  <object id="5" name="nigiri" color="white" shape="box" x="0.300" y="-0.240" z="0.6600" size="0.070"/>
  <object id="6" name="roll" color="black" shape="cylinder" x="0.450" y="0.230" z="0.6750" size="0.100"/>
  <object id="7" name="roll" color="black" shape="cylinder" x="0.450" y="0.100" z="0.6550" size="0.060"/>
  <object id="8" name="roll" color="green" shape="cylinder" x="0.450" y="-0.030" z="0.6550" size="0.060"/>
  <object id="9" name="roll" color="green" shape="cylinder" x="0.450" y="-0.150" z="0.6550" size="0.060"/>
  <object id="10" name="wasabi" color="green" shape="cylinder" x="0.600" y="0.150" z="0.6500" size="0.050"/>
  <object id="11" name="wasabi" color="green" shape="cylinder" x="0.600" y="0.030" z="0.6500" size="0.050"/>
  <object id="12" name="cup" color="white" shape="cylinder" x="0.600" y="-0.100" z="0.6650" size="0.080"/>
  <object id="13" name="cup" color="green" shape="cylinder" x="0.600" y="-0.230" z="0.6650" size="0.080"/>
  <object id="14" name="tray" color="black" shape="box" x="0.330" y="-0.500" z="0.6500" size="0.280"/>
  <object id="15" name="tray" color="black" shape="box" x="0.790" y="-0.500" z="0.6500" size="0.280"/>
  <object id="16" name="bowl" color="red" shape="cylinder" x="0.790" y="0.430" z="0.6500" size="0.220"/>
  <object id="17" name="box" color="brown" shape="box" x="0.340" y="0.570" z="0.6500" size="0.240"/>
  <object id="18" name="wasabi" color="green" shape="cylinder" x="0.780" y="0.440" z="0.6500" size="0.050"/>
  <object id="19" name="roll" color="black" shape="cylinder" x="0.330" y="0.560" z="0.6550" size="0.060"/>
</semantic_map>
