<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 32: bicycle workshop bench. Front row 5 reflectors red/orange/orange/red/white; row 2 spanners big silver 6 / small silver 7 / small red 8, black tyre 9; row 3 bells blue 10 / silver 11, an orange (fruit) 12, black patch 13, silver pump 14. TWO BLACK BOXES: front right (15) and back left (16, holding a red reflector 18); red bucket back right (17) holding a silver bell 19 and a black patch 20. -->
<semantic_map frame="robot">
  <object id="1" name="reflector" color="red" shape="box" x="0.285" y="0.280" z="0.6550" size="0.060"/>
  <object id="2" name="reflector" color="orange" shape="box" x="0.285" y="0.150" z="0.6550" size="0.060"/>
  <object id="3" name="reflector" color="orange" shape="box" x="0.285" y="0.020" z="0.6550" size="0.060"/>
  <object id="4" name="reflector" color="red" shape="box" x="0.285" y="-0.110" z="0.6550" size="0.060"/>
  <object id="5" name="reflector" color="white" shape="box" x="0.285" y="-0.240" z="0.6550" size="0.060"/>
  <object id="6" name="spanner" color="silver" shape="box" x="0.440" y="0.240" z="0.7350" size="0.220"/>
  <object id="7" name="spanner" color="silver" shape="box" x="0.440" y="0.050" z="0.6950" size="0.140"/>
  <object id="8" name="spanner" color="red" shape="box" x="0.440" y="-0.100" z="0.6950" size="0.140"/>
  <object id="9" name="tyre" color="black" shape="cylinder" x="0.440" y="-0.310" z="0.7350" size="0.220"/>
  <object id="10" name="bell" color="blue" shape="cylinder" x="0.610" y="0.250" z="0.6600" size="0.070"/>
  <object id="11" name="bell" color="silver" shape="cylinder" x="0.610" y="0.130" z="0.6600" size="0.070"/>
  <object id="12" name="orange" color="orange" shape="sphere" x="0.610" y="0.010" z="0.6650" size="0.080"/>
  <object id="13" name="patch" color="black" shape="box" x="0.610" y="-0.110" z="0.6550" size="0.060"/>
  <object id="14" name="pump" color="silver" shape="cylinder" x="0.640" y="-0.250" z="0.7350" size="0.220"/>
  <object id="15" name="box" color="black" shape="box" x="0.345" y="-0.545" z="0.6500" size="0.260"/>
  <object id="16" name="box" color="black" shape="box" x="0.760" y="0.420" z="0.6500" size="0.260"/>
  <object id="17" name="bucket" color="red" shape="cylinder" x="0.770" y="-0.460" z="0.6500" size="0.260"/>
  <object id="18" name="reflector" color="red" shape="box" x="0.740" y="0.400" z="0.6550" size="0.060"/>
  <object id="19" name="bell" color="silver" shape="cylinder" x="0.750" y="-0.440" z="0.6600" size="0.070"/>
  <object id="20" name="patch" color="black" shape="box" x="0.800" y="-0.490" z="0.6550" size="0.060"/>
</semantic_map>
