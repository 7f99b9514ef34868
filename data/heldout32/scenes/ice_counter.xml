<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 32: fishmonger's ice counter, crowded (16 loose). Front row 5 snappers red/red/pink/red/silver; row 2 flounders big brown 6 / small brown 7 / small grey 8, pink fillet 9; row 3 lemons yellow 10, yellow 11, green 12, white tub 13, silver scoop 14; back row silver sprats 15, 16. Silver tray front left (17) holding a yellow lemon 21 and a red snapper 22; white box front right (18, empty); TWO BLUE BUCKETS at the back, left (19, empty) and right (20) holding a silver sprat 23. -->
<semantic_map frame="robot">
  <object id="1" name="snapper" color="red" shape="box" x="0.290" y="0.270" z="0.6850" size="0.120"/>
  <object id="2" name="snapper" color="red" shape="box" x="0.290" y="0.140" z="0.6850" size="0.120"/>
  <object id="3" name="snapper" color="pink" shape="box" x="0.290" y="0.010" z="0.6850" size="0.120"/>
  <object id="4" name="snapper" color="red" shape="box" x="0.290" y="-0.120" z="0.6850" size="0.120"/>
  <object id="5" name="snapper" color="silver" shape="box" x="0.290" y="-0.250" z="0.6850" size="0.120"/>
  <object id="6" name="flounder" color="brown" shape="box" x="0.445" y="0.240" z="0.7250" size="0.200"/>
  <object id="7" name="flounder" color="brown" shape="box" x="0.445" y="0.050" z="0.6900" size="0.130"/>
  <object id="8" name="flounder" color="grey" shape="box" x="0.445" y="-0.110" z="0.6900" size="0.130"/>
  <object id="9" name="fillet" color="pink" shape="box" x="0.445" y="-0.270" z="0.7000" size="0.150"/>
  <object id="10" name="lemon" color="yellow" shape="sphere" x="0.600" y="0.260" z="0.6600" size="0.070"/>
  <object id="11" name="lemon" color="yellow" shape="sphere" x="0.600" y="0.140" z="0.6600" size="0.070"/>
  <object id="12" name="lemon" color="green" shape="sphere" x="0.600" y="0.020" z="0.6600" size="0.070"/>
  <object id="13" name="tub" color="white" shape="cylinder" x="0.600" y="-0.120" z="0.6800" size="0.110"/>
  <object id="14" name="scoop" color="silver" shape="box" x="0.600" y="-0.270" z="0.7050" size="0.160"/>
  <object id="15" name="sprat" color="silver" shape="box" x="0.740" y="0.120" z="0.6550" size="0.060"/>
  <object id="16" name="sprat" color="silver" shape="box" x="0.740" y="-0.030" z="0.6550" size="0.060"/>
  <object id="17" name="tray" color="silver" shape="box" x="0.350" y="0.515" z="0.6500" size="0.300"/>
  <object id="18" name="box" color="white" shape="box" x="0.335" y="-0.530" z="0.6500" size="0.260"/>
  <object id="19" name="bucket" color="blue" shape="cylinder" x="0.750" y="0.430" z="0.6500" size="0.260"/>
  <object id="20" name="bucket" color="blue" shape="cylinder" x="0.750" y="-0.420" z="0.6500" size="0.260"/>
  <object id="21" name="lemon" color="yellow" shape="sphere" x="0.310" y="0.490" z="0.6600" size="0.070"/>
  <object id="22" name="snapper" color="red" shape="box" x="0.370" y="0.560" z="0.6850" size="0.120"/>
  <object id="23" name="sprat" color="silver" shape="box" x="0.760" y="-0.400" z="0.6550" size="0.060"/>
</semantic_map>
