<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 9: Workbench: front row of 4 screwdrivers (red, yellow, red, black); row 2 wrenches (big, small, small, all silver) and black tape; row 3 yellow tape, black hammer, red pliers. Two RED boxes, left (12) and right (13); a grey bucket at the back (14) holds silver tape (15) and a blue screwdriver (16). -->
<semantic_map frame="robot">
  <object id="1" name="screwdriver" color="red" shape="cylinder" x="0.300" y="0.280" z="0.7250" size="0.200"/>
  <object id="2" name="screwdriver" color="yellow" shape="cylinder" x="0.300" y="0.140" z="0.7250" size="0.200"/>
  <object id="3" name="screwdriver" color="red" shape="cylinder" x="0.300" y="0.000" z="0.7250" size="0.200"/>
  <object id="4" name="screwdriver" color="black" shape="cylinder" x="0.300" y="-0.140" z="0.7250" size="0.200"/>
  <object id="5" name="wrench" color="silver" shape="box" x="0.470" y="0.260" z="0.7350" size="0.220"/>
  <object id="6" name="wrench" color="silver" shape="box" x="0.470" y="0.090" z="0.6950" size="0.140"/>
  <object id="7" name="wrench" color="silver" shape="box" x="0.470" y="-0.080" z="0.6950" size="0.140"/>
  <object id="8" name="tape" color="black" shape="cylinder" x="0.470" y="-0.250" z="0.6750" size="0.100"/>
  <object id="9" name="tape" color="yellow" shape="cylinder" x="0.640" y="0.220" z="0.6750" size="0.100"/>
  <object id="10" name="hammer" color="black" shape="box" x="0.640" y="0.030" z="0.7650" size="0.280"/>
  <object id="11" name="pliers" color="red" shape="box" x="0.640" y="-0.200" z="0.7150" size="0.180"/>
  <object id="12" name="box" color="red" shape="box" x="0.400" y="0.580" z="0.6500" size="0.260"/>
  <object id="13" name="box" color="red" shape="box" x="0.400" y="-0.580" z="0.6500" size="0.260"/>
  <object id="14" name="bucket" color="grey" shape="cylinder" x="0.820" y="0.000" z="0.6500" size="0.240"/>
  <object id="15" name="tape" color="silver" shape="cylinder" x="0.800" y="0.030" z="0.6750" size="0.100"/>
  <object id="16" name="screwdriver" color="blue" shape="cylinder" x="0.830" y="-0.040" z="0.7250" size="0.200"/>
</semantic_map>
