<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 31: greenhouse potting bench, crowded (16 loose). Front row 5 plant tags white/yellow/white/green/yellow; row 2 geraniums big red 6 / small red 7 / small pink 8, red pruner 9; row 3 brown pellets 10, 11, green cane, white mister, orange begonia; row 4 basil green 15 / purple 16. Brown box front left (17); TWO BLACK TRAYS on the right at the same y, front (18) and back (19); green bucket back left (20) holding a white tag 21 and a brown pellet 22. -->
<semantic_map frame="robot">
  <object id="1" name="tag" color="white" shape="box" x="0.290" y="0.250" z="0.6600" size="0.070"/>
  <object id="2" name="tag" color="yellow" shape="box" x="0.290" y="0.125" z="0.6600" size="0.070"/>
  <object id="3" name="tag" color="white" shape="box" x="0.290" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="tag" color="green" shape="box" x="0.290" y="-0.125" z="0.6600" size="0.070"/>
  <object id="5" name="tag" color="yellow" shape="box" x="0.290" y="-0.250" z="0.6600" size="0.070"/>
  <object id="6" name="geranium" color="red" shape="sphere" x="0.440" y="0.230" z="0.7150" size="0.180"/>
  <object id="7" name="geranium" color="red" shape="sphere" x="0.440" y="0.080" z="0.6800" size="0.110"/>
  <object id="8" name="geranium" color="pink" shape="sphere" x="0.440" y="-0.070" z="0.6800" size="0.110"/>
  <object id="9" name="pruner" color="red" shape="box" x="0.440" y="-0.220" z="0.7000" size="0.150"/>
  <object id="10" name="pellet" color="brown" shape="cylinder" x="0.590" y="0.250" z="0.6450" size="0.040"/>
  <object id="11" name="pellet" color="brown" shape="cylinder" x="0.590" y="0.130" z="0.6450" size="0.040"/>
  <object id="12" name="cane" color="green" shape="cylinder" x="0.590" y="0.000" z="0.7250" size="0.200"/>
  <object id="13" name="mister" color="white" shape="cylinder" x="0.590" y="-0.140" z="0.7250" size="0.200"/>
  <object id="14" name="begonia" color="orange" shape="sphere" x="0.590" y="-0.290" z="0.7050" size="0.160"/>
  <object id="15" name="basil" color="green" shape="sphere" x="0.730" y="0.100" z="0.7000" size="0.150"/>
  <object id="16" name="basil" color="purple" shape="sphere" x="0.730" y="-0.060" z="0.7000" size="0.150"/>
  <object id="17" name="box" color="brown" shape="box" x="0.330" y="0.555" z="0.6500" size="0.240"/>
  <object id="18" name="tray" color="black" shape="box" x="0.360" y="-0.530" z="0.6500" size="0.280"/>
  <object id="19" name="tray" color="black" shape="box" x="0.740" y="-0.530" z="0.6500" size="0.280"/>
  <object id="20" name="bucket" color="green" shape="cylinder" x="0.760" y="0.440" z="0.6500" size="0.260"/>
  <object id="21" name="tag" color="white" shape="box" x="0.740" y="0.420" z="0.6600" size="0.070"/>
  <object id="22" name="pellet" color="brown" shape="cylinder" x="0.790" y="0.470" z="0.6450" size="0.040"/>
</semantic_map>
