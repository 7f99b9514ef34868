<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 43: bicycle hub bench, crowded (16 loose). Front row 5 cleats black/red/black/black/red; row 2 hubs big silver 6 / small silver 7 / small black 8, silver derailleur 9; row 3 lube red 10 / blue 11, yellow grease 12, black brake 13, silver axle 14; back row ferrules silver 15 / black 16. TWO RED BINS front left (17) and front right (18); grey tray back left (19) holding a black cleat 21 and a small silver hub 22; black box back right (20). -->
<semantic_map frame="robot">
  <object id="1" name="cleat" color="black" shape="box" x="0.290" y="0.250" z="0.6550" size="0.060"/>
  <object id="2" name="cleat" color="red" shape="box" x="0.290" y="0.125" z="0.6550" size="0.060"/>
  <object id="3" name="cleat" color="black" shape="box" x="0.290" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="cleat" color="black" shape="box" x="0.290" y="-0.125" z="0.6550" size="0.060"/>
  <object id="5" name="cleat" color="red" shape="box" x="0.290" y="-0.250" z="0.6550" size="0.060"/>
  <object id="6" name="hub" color="silver" shape="cylinder" x="0.440" y="0.230" z="0.6800" size="0.110"/>
  <object id="7" name="hub" color="silver" shape="cylinder" x="0.440" y="0.090" z="0.6600" size="0.070"/>
  <object id="8" name="hub" color="black" shape="cylinder" x="0.440" y="-0.050" z="0.6600" size="0.070"/>
  <object id="9" name="derailleur" color="silver" shape="box" x="0.440" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="lube" color="red" shape="cylinder" x="0.590" y="0.230" z="0.6850" size="0.120"/>
  <object id="11" name="lube" color="blue" shape="cylinder" x="0.590" y="0.090" z="0.6850" size="0.120"/>
  <object id="12" name="grease" color="yellow" shape="cylinder" x="0.590" y="-0.050" z="0.6700" size="0.090"/>
  <object id="13" name="brake" color="black" shape="box" x="0.590" y="-0.190" z="0.6900" size="0.130"/>
  <object id="14" name="axle" color="silver" shape="cylinder" x="0.590" y="-0.345" z="0.6950" size="0.140"/>
  <object id="15" name="ferrule" color="silver" shape="cylinder" x="0.730" y="0.080" z="0.6400" size="0.030"/>
  <object id="16" name="ferrule" color="black" shape="cylinder" x="0.730" y="-0.060" z="0.6400" size="0.030"/>
  <object id="17" name="bin" color="red" shape="cylinder" x="0.380" y="0.540" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="red" shape="cylinder" x="0.390" y="-0.545" z="0.6500" size="0.260"/>
  <object id="19" name="tray" color="grey" shape="box" x="0.790" y="0.445" z="0.6500" size="0.300"/>
  <object id="20" name="box" color="black" shape="box" x="0.800" y="-0.430" z="0.6500" size="0.260"/>
  <object id="21" name="cleat" color="black" shape="box" x="0.760" y="0.400" z="0.6550" size="0.060"/>
  <object id="22" name="hub" color="silver" shape="cylinder" x="0.815" y="0.495" z="0.6600" size="0.070"/>
</semantic_map>
