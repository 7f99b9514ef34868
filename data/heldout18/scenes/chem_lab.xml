<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 18: school chemistry lab bench: front row beakers big blue, small blue, small green, big green; row 2 flasks green/green/yellow, black goggles, red magnet; row 3 blue burner, silver spatula, black dropper. White tray (left, 13), yellow bin (right, 14), black box (back right, 15) holding a red magnet 16 and a spatula 17. -->
<semantic_map frame="robot">
  <object id="1" name="beaker" color="blue" shape="cylinder" x="0.300" y="0.230" z="0.6850" size="0.120"/>
  <object id="2" name="beaker" color="blue" shape="cylinder" x="0.300" y="0.090" z="0.6650" size="0.080"/>
  <object id="3" name="beaker" color="green" shape="cylinder" x="0.300" y="-0.050" z="0.6650" size="0.080"/>
  <object id="4" name="beaker" color="green" shape="cylinder" x="0.300" y="-0.190" z="0.6850" size="0.120"/>
  <object id="5" name="flask" color="green" shape="cone" x="0.460" y="0.250" z="0.7000" size="0.150"/>
  <object id="6" name="flask" color="green" shape="cone" x="0.460" y="0.100" z="0.7000" size="0.150"/>
  <object id="7" name="flask" color="yellow" shape="cone" x="0.460" y="-0.050" z="0.7000" size="0.150"/>
  <object id="8" name="goggles" color="black" shape="box" x="0.460" y="-0.200" z="0.7050" size="0.160"/>
  <object id="9" name="magnet" color="red" shape="box" x="0.460" y="-0.330" z="0.6550" size="0.060"/>
  <object id="10" name="burner" color="blue" shape="cylinder" x="0.620" y="0.200" z="0.6750" size="0.100"/>
  <object id="11" name="spatula" color="silver" shape="box" x="0.620" y="0.040" z="0.7000" size="0.150"/>
  <object id="12" name="dropper" color="black" shape="cylinder" x="0.620" y="-0.120" z="0.6700" size="0.090"/>
  <object id="13" name="tray" color="white" shape="box" x="0.350" y="0.560" z="0.6500" size="0.260"/>
  <object id="14" name="bin" color="yellow" shape="cylinder" x="0.380" y="-0.580" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="black" shape="box" x="0.800" y="-0.150" z="0.6500" size="0.260"/>
  <object id="16" name="magnet" color="red" shape="box" x="0.790" y="-0.180" z="0.6550" size="0.060"/>
  <object id="17" name="spatula" color="silver" shape="box" x="0.820" y="-0.110" z="0.7000" size="0.150"/>
</semantic_map>
