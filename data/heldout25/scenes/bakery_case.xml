<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 25: bakery display case. Front row 4 macarons pink/green/pink/pink (even); row 2 donuts big brown 5 / small brown 6 / small pink 7, eclairs brown 8 / white 9; row 3 croissants big 10 / small 11 (yellow), red tart, brown brownie, white loaf. TWO WHITE BOXES at the back, left (15) and right (16); silver tray front left (17) holding a small pink donut 19 and a pink macaron 20; brown basket front right (18). -->
<semantic_map frame="robot">
  <object id="1" name="macaron" color="pink" shape="cylinder" x="0.300" y="0.210" z="0.6475" size="0.045"/>
  <object id="2" name="macaron" color="green" shape="cylinder" x="0.300" y="0.070" z="0.6475" size="0.045"/>
  <object id="3" name="macaron" color="pink" shape="cylinder" x="0.300" y="-0.070" z="0.6475" size="0.045"/>
  <object id="4" name="macaron" color="pink" shape="cylinder" x="0.300" y="-0.210" z="0.6475" size="0.045"/>
  <object id="5" name="donut" color="brown" shape="cylinder" x="0.450" y="0.250" z="0.6800" size="0.110"/>
  <object id="6" name="donut" color="brown" shape="cylinder" x="0.450" y="0.110" z="0.6625" size="0.075"/>
  <object id="7" name="donut" color="pink" shape="cylinder" x="0.450" y="-0.030" z="0.6625" size="0.075"/>
  <object id="8" name="eclair" color="brown" shape="box" x="0.450" y="-0.180" z="0.6950" size="0.140"/>
  <object id="9" name="eclair" color="white" shape="box" x="0.450" y="-0.320" z="0.6950" size="0.140"/>
  <object id="10" name="croissant" color="yellow" shape="box" x="0.600" y="0.220" z="0.7000" size="0.150"/>
  <object id="11" name="croissant" color="yellow" shape="box" x="0.600" y="0.070" z="0.6750" size="0.100"/>
  <object id="12" name="tart" color="red" shape="cylinder" x="0.600" y="-0.080" z="0.6700" size="0.090"/>
  <object id="13" name="brownie" color="brown" shape="box" x="0.600" y="-0.220" z="0.6650" size="0.080"/>
  <object id="14" name="loaf" color="white" shape="box" x="0.610" y="-0.370" z="0.7150" size="0.180"/>
  <object id="15" name="box" color="white" shape="box" x="0.785" y="0.420" z="0.6500" size="0.240"/>
  <object id="16" name="box" color="white" shape="box" x="0.785" y="-0.420" z="0.6500" size="0.240"/>
  <object id="17" name="tray" color="silver" shape="box" x="0.340" y="0.520" z="0.6500" size="0.280"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.350" y="-0.520" z="0.6500" size="0.260"/>
  <object id="19" name="donut" color="pink" shape="cylinder" x="0.320" y="0.500" z="0.6625" size="0.075"/>
  <object id="20" name="macaron" color="pink" shape="cylinder" x="0.370" y="0.550" z="0.6475" size="0.045"/>
</semantic_map>
