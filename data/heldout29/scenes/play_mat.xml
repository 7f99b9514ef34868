<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 29: child's playroom floor mat (en). Front row 5 blocks red/yellow/red/blue/yellow (one size); row 2 cars big red 6 / small red 7 / small blue 8, yellow truck 9; row 3 balls big blue 10 / small red 11 / small green 12, brown teddy 13; row 4 a red block 14. TWO RED BOXES in front, big left (15) and small right (16); yellow bucket back left (17, holding a small green ball 19 and a blue block 20); blue basket back right (18, empty). -->
<semantic_map frame="robot">
  <object id="1" name="block" color="red" shape="box" x="0.290" y="0.250" z="0.6500" size="0.050"/>
  <object id="2" name="block" color="yellow" shape="box" x="0.290" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="block" color="red" shape="box" x="0.290" y="-0.005" z="0.6500" size="0.050"/>
  <object id="4" name="block" color="blue" shape="box" x="0.290" y="-0.130" z="0.6500" size="0.050"/>
  <object id="5" name="block" color="yellow" shape="box" x="0.290" y="-0.260" z="0.6500" size="0.050"/>
  <object id="6" name="car" color="red" shape="box" x="0.440" y="0.240" z="0.6950" size="0.140"/>
  <object id="7" name="car" color="red" shape="box" x="0.440" y="0.090" z="0.6650" size="0.080"/>
  <object id="8" name="car" color="blue" shape="box" x="0.440" y="-0.050" z="0.6650" size="0.080"/>
  <object id="9" name="truck" color="yellow" shape="box" x="0.440" y="-0.230" z="0.7150" size="0.180"/>
  <object id="10" name="ball" color="blue" shape="sphere" x="0.600" y="0.220" z="0.6850" size="0.120"/>
  <object id="11" name="ball" color="red" shape="sphere" x="0.600" y="0.080" z="0.6600" size="0.070"/>
  <object id="12" name="ball" color="green" shape="sphere" x="0.600" y="-0.060" z="0.6600" size="0.070"/>
  <object id="13" name="teddy" color="brown" shape="box" x="0.600" y="-0.230" z="0.7250" size="0.200"/>
  <object id="14" name="block" color="red" shape="box" x="0.740" y="0.050" z="0.6500" size="0.050"/>
  <object id="15" name="box" color="red" shape="box" x="0.380" y="0.520" z="0.6500" size="0.300"/>
  <object id="16" name="box" color="red" shape="box" x="0.380" y="-0.530" z="0.6500" size="0.200"/>
  <object id="17" name="bucket" color="yellow" shape="cylinder" x="0.780" y="0.400" z="0.6500" size="0.220"/>
  <object id="18" name="basket" color="blue" shape="box" x="0.780" y="-0.420" z="0.6500" size="0.260"/>
  <object id="19" name="ball" color="green" shape="sphere" x="0.770" y="0.390" z="0.6600" size="0.070"/>
  <object id="20" name="block" color="blue" shape="box" x="0.800" y="0.430" z="0.6500" size="0.050"/>
</semantic_map>
