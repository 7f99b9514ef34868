<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 38: sewing and craft table. Front row 4 toggles blue/brown/blue/blue (even); row 2 yarn big red 5 / small red 6 / small green 7, silver awl 8; row 3 felt green 9 / pink 10, white lace 11. TWO BROWN BASKETS at the back, left (12, holding a small green yarn 16 and a blue toggle 17) and right (13); pink box front left (14); green bowl front right (15) holding a brown toggle 18. -->
<semantic_map frame="robot">
  <object id="1" name="toggle" color="blue" shape="cylinder" x="0.320" y="0.210" z="0.6500" size="0.050"/>
  <object id="2" name="toggle" color="brown" shape="cylinder" x="0.320" y="0.070" z="0.6500" size="0.050"/>
  <object id="3" name="toggle" color="blue" shape="cylinder" x="0.320" y="-0.070" z="0.6500" size="0.050"/>
  <object id="4" name="toggle" color="blue" shape="cylinder" x="0.320" y="-0.210" z="0.6500" size="0.050"/>
  <object id="5" name="yarn" color="red" shape="sphere" x="0.470" y="0.240" z="0.6900" size="0.130"/>
  <object id="6" name="yarn" color="red" shape="sphere" x="0.470" y="0.090" z="0.6650" size="0.080"/>
  <object id="7" name="yarn" color="green" shape="sphere" x="0.470" y="-0.040" z="0.6650" size="0.080"/>
  <object id="8" name="awl" color="silver" shape="cylinder" x="0.470" y="-0.190" z="0.6850" size="0.120"/>
  <object id="9" name="felt" color="green" shape="box" x="0.620" y="0.230" z="0.7000" size="0.150"/>
  <object id="10" name="felt" color="pink" shape="box" x="0.620" y="0.060" z="0.7000" size="0.150"/>
  <object id="11" name="lace" color="white" shape="cylinder" x="0.620" y="-0.100" z="0.6850" size="0.120"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.790" y="0.420" z="0.6500" size="0.280"/>
  <object id="13" name="basket" color="brown" shape="box" x="0.790" y="-0.420" z="0.6500" size="0.280"/>
  <object id="14" name="box" color="pink" shape="box" x="0.330" y="0.470" z="0.6500" size="0.220"/>
  <object id="15" name="bowl" color="green" shape="cylinder" x="0.330" y="-0.470" z="0.6500" size="0.200"/>
  <object id="16" name="yarn" color="green" shape="sphere" x="0.770" y="0.400" z="0.6650" size="0.080"/>
  <object id="17" name="toggle" color="blue" shape="cylinder" x="0.820" y="0.460" z="0.6500" size="0.050"/>
  <object id="18" name="toggle" color="brown" shape="cylinder" x="0.320" y="-0.460" z="0.6500" size="0.050"/>
</semantic_map>
