<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 37: jeweller's workbench. Front row 4 rings gold/silver/gold/gold (even row); row 2 bangles big silver 5 / small silver 6 / small gold 7, black loupe 8; row 3 brooches green 9 / red 10 / green 11, red pendant 12; back row silver mandrel 13, gold locket 14. TWO RED BOWLS, front right (15) and back left (16, holding a gold bangle 21); black tray back right (17) holding a silver ring 19 and a red brooch 20; blue box front left (18). -->
<semantic_map frame="robot">
  <object id="1" name="ring" color="gold" shape="torus" x="0.290" y="0.210" z="0.6450" size="0.040"/>
  <object id="2" name="ring" color="silver" shape="torus" x="0.290" y="0.070" z="0.6450" size="0.040"/>
  <object id="3" name="ring" color="gold" shape="torus" x="0.290" y="-0.070" z="0.6450" size="0.040"/>
  <object id="4" name="ring" color="gold" shape="torus" x="0.290" y="-0.210" z="0.6450" size="0.040"/>
  <object id="5" name="bangle" color="silver" shape="torus" x="0.430" y="0.240" z="0.6750" size="0.100"/>
  <object id="6" name="bangle" color="silver" shape="torus" x="0.430" y="0.100" z="0.6600" size="0.070"/>
  <object id="7" name="bangle" color="gold" shape="torus" x="0.430" y="-0.040" z="0.6600" size="0.070"/>
  <object id="8" name="loupe" color="black" shape="cylinder" x="0.430" y="-0.190" z="0.6550" size="0.060"/>
  <object id="9" name="brooch" color="green" shape="box" x="0.570" y="0.220" z="0.6500" size="0.050"/>
  <object id="10" name="brooch" color="red" shape="box" x="0.570" y="0.080" z="0.6500" size="0.050"/>
  <object id="11" name="brooch" color="green" shape="box" x="0.570" y="-0.060" z="0.6500" size="0.050"/>
  <object id="12" name="pendant" color="red" shape="box" x="0.570" y="-0.200" z="0.6500" size="0.050"/>
  <object id="13" name="mandrel" color="silver" shape="cylinder" x="0.710" y="0.060" z="0.7250" size="0.200"/>
  <object id="14" name="locket" color="gold" shape="box" x="0.710" y="-0.120" z="0.6500" size="0.050"/>
  <object id="15" name="bowl" color="red" shape="cylinder" x="0.330" y="-0.500" z="0.6500" size="0.200"/>
  <object id="16" name="bowl" color="red" shape="cylinder" x="0.740" y="0.440" z="0.6500" size="0.200"/>
  <object id="17" name="tray" color="black" shape="box" x="0.760" y="-0.420" z="0.6500" size="0.300"/>
  <object id="18" name="box" color="blue" shape="box" x="0.330" y="0.480" z="0.6500" size="0.200"/>
  <object id="19" name="ring" color="silver" shape="torus" x="0.730" y="-0.380" z="0.6450" size="0.040"/>
  <object id="20" name="brooch" color="red" shape="box" x="0.800" y="-0.460" z="0.6500" size="0.050"/>
  <object id="21" name="bangle" color="gold" shape="torus" x="0.740" y="0.440" z="0.6600" size="0.070"/>
</semantic_map>
