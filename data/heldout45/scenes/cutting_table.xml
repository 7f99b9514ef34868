<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 45: a tailor's cutting table, crowded (16 loose). Front row 5 buttons red/black/white/red/red; row 2 spools big blue 6 / small blue 7 / small yellow 8, red pincushion 9, white chalk 10; row 3 scraps blue 11 / white 12 / red 13, silver scissors 14; back row silver thimble 15, blue chalk 16. TWO BROWN BASKETS at the back at the same x, left (17) and right (18); white box front right (19) holding a red button 21 and a small blue spool 22; yellow tray front left (20), empty. -->
<semantic_map frame="robot">
  <object id="1" name="button" color="red" shape="cylinder" x="0.290" y="0.250" z="0.6400" size="0.030"/>
  <object id="2" name="button" color="black" shape="cylinder" x="0.290" y="0.140" z="0.6400" size="0.030"/>
  <object id="3" name="button" color="white" shape="cylinder" x="0.290" y="0.035" z="0.6400" size="0.030"/>
  <object id="4" name="button" color="red" shape="cylinder" x="0.290" y="-0.075" z="0.6400" size="0.030"/>
  <object id="5" name="button" color="red" shape="cylinder" x="0.290" y="-0.185" z="0.6400" size="0.030"/>
  <object id="6" name="spool" color="blue" shape="cylinder" x="0.430" y="0.240" z="0.6650" size="0.080"/>
  <object id="7" name="spool" color="blue" shape="cylinder" x="0.430" y="0.110" z="0.6500" size="0.050"/>
  <object id="8" name="spool" color="yellow" shape="cylinder" x="0.430" y="-0.010" z="0.6500" size="0.050"/>
  <object id="9" name="pincushion" color="red" shape="sphere" x="0.430" y="-0.150" z="0.6700" size="0.090"/>
  <object id="10" name="chalk" color="white" shape="box" x="0.430" y="-0.280" z="0.6500" size="0.050"/>
  <object id="11" name="scrap" color="blue" shape="box" x="0.575" y="0.230" z="0.6950" size="0.140"/>
  <object id="12" name="scrap" color="white" shape="box" x="0.575" y="0.070" z="0.6950" size="0.140"/>
  <object id="13" name="scrap" color="red" shape="box" x="0.575" y="-0.090" z="0.6950" size="0.140"/>
  <object id="14" name="scissors" color="silver" shape="box" x="0.575" y="-0.260" z="0.7150" size="0.180"/>
  <object id="15" name="thimble" color="silver" shape="cylinder" x="0.715" y="0.120" z="0.6375" size="0.025"/>
  <object id="16" name="chalk" color="blue" shape="box" x="0.715" y="-0.040" z="0.6500" size="0.050"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.790" y="0.430" z="0.6500" size="0.280"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.790" y="-0.430" z="0.6500" size="0.280"/>
  <object id="19" name="box" color="white" shape="box" x="0.330" y="-0.500" z="0.6500" size="0.240"/>
  <object id="20" name="tray" color="yellow" shape="box" x="0.350" y="0.490" z="0.6500" size="0.260"/>
  <object id="21" name="button" color="red" shape="cylinder" x="0.310" y="-0.480" z="0.6400" size="0.030"/>
  <object id="22" name="spool" color="blue" shape="cylinder" x="0.350" y="-0.530" z="0.6500" size="0.050"/>
</semantic_map>
