<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 38: car mechanic's parts bench, crowded (16 loose). Front row 5 gaskets black/black/red/black/red; row 2 bearings big silver 6 / small silver 7 / small black 8, red caliper 9; row 3 silver pistons 10, 11, black pulley 12, yellow dipstick 13; back row black hose 14, red hose 15, black belt 16. TWO GREY TRAYS front left (17) and front right (18); red box back left (19) holding a black gasket 20 and a silver piston 21; yellow bin back right (22). -->
<semantic_map frame="robot">
  <object id="1" name="gasket" color="black" shape="cylinder" x="0.300" y="0.260" z="0.6650" size="0.080"/>
  <object id="2" name="gasket" color="black" shape="cylinder" x="0.300" y="0.130" z="0.6650" size="0.080"/>
  <object id="3" name="gasket" color="red" shape="cylinder" x="0.300" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="gasket" color="black" shape="cylinder" x="0.300" y="-0.130" z="0.6650" size="0.080"/>
  <object id="5" name="gasket" color="red" shape="cylinder" x="0.300" y="-0.260" z="0.6650" size="0.080"/>
  <object id="6" name="bearing" color="silver" shape="cylinder" x="0.450" y="0.250" z="0.6850" size="0.120"/>
  <object id="7" name="bearing" color="silver" shape="cylinder" x="0.450" y="0.110" z="0.6600" size="0.070"/>
  <object id="8" name="bearing" color="black" shape="cylinder" x="0.450" y="-0.030" z="0.6600" size="0.070"/>
  <object id="9" name="caliper" color="red" shape="box" x="0.450" y="-0.210" z="0.7000" size="0.150"/>
  <object id="10" name="piston" color="silver" shape="cylinder" x="0.620" y="0.250" z="0.6750" size="0.100"/>
  <object id="11" name="piston" color="silver" shape="cylinder" x="0.620" y="0.130" z="0.6750" size="0.100"/>
  <object id="12" name="pulley" color="black" shape="cylinder" x="0.620" y="0.000" z="0.6950" size="0.140"/>
  <object id="13" name="dipstick" color="yellow" shape="box" x="0.620" y="-0.230" z="0.7050" size="0.160"/>
  <object id="14" name="hose" color="black" shape="cylinder" x="0.770" y="0.180" z="0.6950" size="0.140"/>
  <object id="15" name="hose" color="red" shape="cylinder" x="0.770" y="0.030" z="0.6950" size="0.140"/>
  <object id="16" name="belt" color="black" shape="box" x="0.770" y="-0.130" z="0.7050" size="0.160"/>
  <object id="17" name="tray" color="grey" shape="box" x="0.330" y="0.530" z="0.6500" size="0.260"/>
  <object id="18" name="tray" color="grey" shape="box" x="0.330" y="-0.530" z="0.6500" size="0.260"/>
  <object id="19" name="box" color="red" shape="box" x="0.790" y="0.460" z="0.6500" size="0.300"/>
  <object id="20" name="gasket" color="black" shape="cylinder" x="0.760" y="0.420" z="0.6650" size="0.080"/>
  <object id="21" name="piston" color="silver" shape="cylinder" x="0.820" y="0.500" z="0.6750" size="0.100"/>
  <object id="22" name="bin" color="yellow" shape="cylinder" x="0.800" y="-0.460" z="0.6500" size="0.260"/>
</semantic_map>
