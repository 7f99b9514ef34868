<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 33: model-railway table (en). Front row 4 wagons red/green/red/red (even: no middle wagon; middle red = 3); row 2 locomotives big black 5 / small black 6 / small green 7, red signal 8; row 3 figurines yellow 9 / blue 10 / yellow 11, green tree 12. TWO RED BOXES at the back, left (13) and right (14); green tray front right (15) holding a red wagon 16 and a blue figurine 17; grey bin front left (18). -->
<semantic_map frame="robot">
  <object id="1" name="wagon" color="red" shape="box" x="0.300" y="0.240" z="0.6700" size="0.090"/>
  <object id="2" name="wagon" color="green" shape="box" x="0.300" y="0.080" z="0.6700" size="0.090"/>
  <object id="3" name="wagon" color="red" shape="box" x="0.300" y="-0.080" z="0.6700" size="0.090"/>
  <object id="4" name="wagon" color="red" shape="box" x="0.300" y="-0.240" z="0.6700" size="0.090"/>
  <object id="5" name="locomotive" color="black" shape="box" x="0.450" y="0.230" z="0.7150" size="0.180"/>
  <object id="6" name="locomotive" color="black" shape="box" x="0.450" y="0.060" z="0.6800" size="0.110"/>
  <object id="7" name="locomotive" color="green" shape="box" x="0.450" y="-0.090" z="0.6800" size="0.110"/>
  <object id="8" name="signal" color="red" shape="cylinder" x="0.450" y="-0.230" z="0.6750" size="0.100"/>
  <object id="9" name="figurine" color="yellow" shape="cylinder" x="0.600" y="0.200" z="0.6500" size="0.050"/>
  <object id="10" name="figurine" color="blue" shape="cylinder" x="0.600" y="0.080" z="0.6500" size="0.050"/>
  <object id="11" name="figurine" color="yellow" shape="cylinder" x="0.600" y="-0.040" z="0.6500" size="0.050"/>
  <object id="12" name="tree" color="green" shape="cone" x="0.600" y="-0.200" z="0.6950" size="0.140"/>
  <object id="13" name="box" color="red" shape="box" x="0.770" y="0.430" z="0.6500" size="0.240"/>
  <object id="14" name="box" color="red" shape="box" x="0.770" y="-0.430" z="0.6500" size="0.240"/>
  <object id="15" name="tray" color="green" shape="box" x="0.330" y="-0.540" z="0.6500" size="0.280"/>
  <object id="16" name="wagon" color="red" shape="box" x="0.310" y="-0.510" z="0.6700" size="0.090"/>
  <object id="17" name="figurine" color="blue" shape="cylinder" x="0.360" y="-0.570" z="0.6500" size="0.050"/>
  <object id="18" name="bin" color="grey" shape="cylinder" x="0.330" y="0.540" z="0.6500" size="0.240"/>
</semantic_map>
