<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 42: camping-gear table. Front row 5 matchboxes red/yellow/red/green/yellow; row 2 stoves big silver 6 / small silver 7 / small green 8, red multitool 9; row 3 grey flints 10, 11, orange poncho 12, black firesteel 13; back blue gaiter 14. TWO GREEN BUCKETS on the right at the same y, front (15) and back (16, holding a green matchbox 21); brown basket on the left (17) holding a red matchbox 19 and a grey flint 20; black bin back left (18, empty). -->
<semantic_map frame="robot">
  <object id="1" name="matchbox" color="red" shape="box" x="0.280" y="0.262" z="0.6550" size="0.060"/>
  <object id="2" name="matchbox" color="yellow" shape="box" x="0.280" y="0.131" z="0.6550" size="0.060"/>
  <object id="3" name="matchbox" color="red" shape="box" x="0.280" y="0.004" z="0.6550" size="0.060"/>
  <object id="4" name="matchbox" color="green" shape="box" x="0.280" y="-0.123" z="0.6550" size="0.060"/>
  <object id="5" name="matchbox" color="yellow" shape="box" x="0.280" y="-0.251" z="0.6550" size="0.060"/>
  <object id="6" name="stove" color="silver" shape="cylinder" x="0.430" y="0.230" z="0.7250" size="0.200"/>
  <object id="7" name="stove" color="silver" shape="cylinder" x="0.430" y="0.040" z="0.6900" size="0.130"/>
  <object id="8" name="stove" color="green" shape="cylinder" x="0.430" y="-0.120" z="0.6900" size="0.130"/>
  <object id="9" name="multitool" color="red" shape="box" x="0.430" y="-0.270" z="0.6750" size="0.100"/>
  <object id="10" name="flint" color="grey" shape="box" x="0.600" y="0.190" z="0.6500" size="0.050"/>
  <object id="11" name="flint" color="grey" shape="box" x="0.600" y="0.060" z="0.6500" size="0.050"/>
  <object id="12" name="poncho" color="orange" shape="box" x="0.600" y="-0.100" z="0.7350" size="0.220"/>
  <object id="13" name="firesteel" color="black" shape="cylinder" x="0.600" y="-0.290" z="0.6850" size="0.120"/>
  <object id="14" name="gaiter" color="blue" shape="box" x="0.740" y="0.000" z="0.7150" size="0.180"/>
  <object id="15" name="bucket" color="green" shape="cylinder" x="0.325" y="-0.545" z="0.6500" size="0.240"/>
  <object id="16" name="bucket" color="green" shape="cylinder" x="0.735" y="-0.545" z="0.6500" size="0.240"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.420" y="0.560" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="black" shape="cylinder" x="0.790" y="0.420" z="0.6500" size="0.220"/>
  <object id="19" name="matchbox" color="red" shape="box" x="0.400" y="0.540" z="0.6550" size="0.060"/>
  <object id="20" name="flint" color="grey" shape="box" x="0.450" y="0.590" z="0.6500" size="0.050"/>
  <object id="21" name="matchbox" color="green" shape="box" x="0.740" y="-0.560" z="0.6550" size="0.060"/>
</semantic_map>
