<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 19: home pantry / baking, crowded (16 loose): front row 5 jars white/red/white/blue/white; row 2 cookie cutters red big, red small, green small, yellow big + whisks big/small; row 3 flour big, red oven mitt, sieve, white timer, flour small. black tray (left), brown basket (right), white bowl (back) holding a small green cutter 20 and a red jar 21 -->
<semantic_map frame="robot">
  <object id="1" name="jar" color="white" shape="cylinder" x="0.320" y="0.260" z="0.6750" size="0.100"/>
  <object id="2" name="jar" color="red" shape="cylinder" x="0.320" y="0.140" z="0.6750" size="0.100"/>
  <object id="3" name="jar" color="white" shape="cylinder" x="0.320" y="0.020" z="0.6750" size="0.100"/>
  <object id="4" name="jar" color="blue" shape="cylinder" x="0.320" y="-0.100" z="0.6750" size="0.100"/>
  <object id="5" name="jar" color="white" shape="cylinder" x="0.320" y="-0.220" z="0.6750" size="0.100"/>
  <object id="6" name="cutter" color="red" shape="star" x="0.470" y="0.280" z="0.6700" size="0.090"/>
  <object id="7" name="cutter" color="red" shape="star" x="0.470" y="0.170" z="0.6525" size="0.055"/>
  <object id="8" name="cutter" color="green" shape="star" x="0.470" y="0.070" z="0.6525" size="0.055"/>
  <object id="9" name="cutter" color="yellow" shape="star" x="0.470" y="-0.030" z="0.6700" size="0.090"/>
  <object id="10" name="whisk" color="silver" shape="cylinder" x="0.470" y="-0.160" z="0.7750" size="0.300"/>
  <object id="11" name="whisk" color="silver" shape="cylinder" x="0.470" y="-0.300" z="0.7250" size="0.200"/>
  <object id="12" name="flour" color="white" shape="box" x="0.620" y="0.250" z="0.7350" size="0.220"/>
  <object id="13" name="mitt" color="red" shape="box" x="0.620" y="0.090" z="0.7150" size="0.180"/>
  <object id="14" name="sieve" color="silver" shape="cylinder" x="0.620" y="-0.060" z="0.7250" size="0.200"/>
  <object id="15" name="timer" color="white" shape="cylinder" x="0.620" y="-0.190" z="0.6600" size="0.070"/>
  <object id="16" name="flour" color="white" shape="box" x="0.620" y="-0.310" z="0.7000" size="0.150"/>
  <object id="17" name="tray" color="black" shape="box" x="0.400" y="0.560" z="0.6500" size="0.320"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.380" y="-0.570" z="0.6500" size="0.300"/>
  <object id="19" name="bowl" color="white" shape="cylinder" x="0.840" y="0.080" z="0.6500" size="0.260"/>
  <object id="20" name="cutter" color="green" shape="star" x="0.820" y="0.110" z="0.6525" size="0.055"/>
  <object id="21" name="jar" color="red" shape="cylinder" x="0.860" y="0.040" z="0.6750" size="0.100"/>
</semantic_map>
