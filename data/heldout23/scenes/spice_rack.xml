<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 23: kitchen spice rack. Front row of SIX jars red/brown/green/red/brown/red (one size); row 2 pepper mills big black 7 / small black 8 / small white 9, brown nutmeg 10; row 3 bay-leaf packets green 11 / green 12 / brown 13, white jar 14. TWO BROWN BASKETS, front left 15 (a green packet 20 inside) and back right 16; green tray back left 17 (a red jar 19 inside); white bowl front right 18. -->
<semantic_map frame="robot">
  <object id="1" name="jar" color="red" shape="cylinder" x="0.300" y="0.275" z="0.6600" size="0.070"/>
  <object id="2" name="jar" color="brown" shape="cylinder" x="0.300" y="0.165" z="0.6600" size="0.070"/>
  <object id="3" name="jar" color="green" shape="cylinder" x="0.300" y="0.055" z="0.6600" size="0.070"/>
  <object id="4" name="jar" color="red" shape="cylinder" x="0.300" y="-0.055" z="0.6600" size="0.070"/>
  <object id="5" name="jar" color="brown" shape="cylinder" x="0.300" y="-0.165" z="0.6600" size="0.070"/>
  <object id="6" name="jar" color="red" shape="cylinder" x="0.300" y="-0.275" z="0.6600" size="0.070"/>
  <object id="7" name="mill" color="black" shape="cylinder" x="0.460" y="0.230" z="0.7150" size="0.180"/>
  <object id="8" name="mill" color="black" shape="cylinder" x="0.460" y="0.060" z="0.6850" size="0.120"/>
  <object id="9" name="mill" color="white" shape="cylinder" x="0.460" y="-0.090" z="0.6850" size="0.120"/>
  <object id="10" name="nutmeg" color="brown" shape="sphere" x="0.460" y="-0.230" z="0.6500" size="0.050"/>
  <object id="11" name="packet" color="green" shape="box" x="0.620" y="0.180" z="0.6750" size="0.100"/>
  <object id="12" name="packet" color="green" shape="box" x="0.620" y="0.040" z="0.6750" size="0.100"/>
  <object id="13" name="packet" color="brown" shape="box" x="0.620" y="-0.100" z="0.6750" size="0.100"/>
  <object id="14" name="jar" color="white" shape="cylinder" x="0.620" y="-0.250" z="0.6600" size="0.070"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.330" y="0.560" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.780" y="-0.480" z="0.6500" size="0.260"/>
  <object id="17" name="tray" color="green" shape="box" x="0.790" y="0.410" z="0.6500" size="0.280"/>
  <object id="18" name="bowl" color="white" shape="cylinder" x="0.340" y="-0.560" z="0.6500" size="0.220"/>
  <object id="19" name="jar" color="red" shape="cylinder" x="0.780" y="0.430" z="0.6600" size="0.070"/>
  <object id="20" name="packet" color="green" shape="box" x="0.320" y="0.550" z="0.6750" size="0.100"/>
</semantic_map>
