<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 34: hardware shop sorting bench, crowded (16 loose). Front row 5 grommets black/silver/black/black/silver; row 2 brackets big silver 6 / small silver 7 / small black 8, black latch 9; row 3 brown dowels 10, 11, casters big black 12 / small black 13, silver latch 14; row 4 spacers white 15 / red 16. TWO BLUE BINS at the back, left (17, holding a black grommet 21 and a white spacer 22) and right (18); red tray front right (19) holding a small silver bracket 23; yellow box front left (20). -->
<semantic_map frame="robot">
  <object id="1" name="grommet" color="black" shape="cylinder" x="0.290" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="grommet" color="silver" shape="cylinder" x="0.290" y="0.125" z="0.6450" size="0.040"/>
  <object id="3" name="grommet" color="black" shape="cylinder" x="0.290" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="grommet" color="black" shape="cylinder" x="0.290" y="-0.125" z="0.6450" size="0.040"/>
  <object id="5" name="grommet" color="silver" shape="cylinder" x="0.290" y="-0.250" z="0.6450" size="0.040"/>
  <object id="6" name="bracket" color="silver" shape="box" x="0.430" y="0.230" z="0.7000" size="0.150"/>
  <object id="7" name="bracket" color="silver" shape="box" x="0.430" y="0.080" z="0.6700" size="0.090"/>
  <object id="8" name="bracket" color="black" shape="box" x="0.430" y="-0.070" z="0.6700" size="0.090"/>
  <object id="9" name="latch" color="black" shape="box" x="0.430" y="-0.220" z="0.6600" size="0.070"/>
  <object id="10" name="dowel" color="brown" shape="cylinder" x="0.570" y="0.240" z="0.6850" size="0.120"/>
  <object id="11" name="dowel" color="brown" shape="cylinder" x="0.570" y="0.100" z="0.6850" size="0.120"/>
  <object id="12" name="caster" color="black" shape="cylinder" x="0.570" y="-0.040" z="0.6750" size="0.100"/>
  <object id="13" name="caster" color="black" shape="cylinder" x="0.570" y="-0.170" z="0.6550" size="0.060"/>
  <object id="14" name="latch" color="silver" shape="box" x="0.570" y="-0.300" z="0.6600" size="0.070"/>
  <object id="15" name="spacer" color="white" shape="cylinder" x="0.710" y="0.090" z="0.6400" size="0.030"/>
  <object id="16" name="spacer" color="red" shape="cylinder" x="0.710" y="-0.060" z="0.6400" size="0.030"/>
  <object id="17" name="bin" color="blue" shape="cylinder" x="0.760" y="0.440" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="blue" shape="cylinder" x="0.760" y="-0.440" z="0.6500" size="0.260"/>
  <object id="19" name="tray" color="red" shape="box" x="0.340" y="-0.560" z="0.6500" size="0.280"/>
  <object id="20" name="box" color="yellow" shape="box" x="0.340" y="0.560" z="0.6500" size="0.240"/>
  <object id="21" name="grommet" color="black" shape="cylinder" x="0.740" y="0.410" z="0.6450" size="0.040"/>
  <object id="22" name="spacer" color="white" shape="cylinder" x="0.790" y="0.480" z="0.6400" size="0.030"/>
  <object id="23" name="bracket" color="silver" shape="box" x="0.330" y="-0.540" z="0.6700" size="0.090"/>
</semantic_map>
