<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 23: hardware-store counter. Front row 5 nuts silver/black/silver/silver/black; row 2 bolts big silver 6 / small silver 7 / small black 8, washers silver 9 / black 10; row 3 padlocks big red 11 / small red 12 / small blue 13, silver hinge 14. THREE GREY BUCKETS in a line at the back, left 15 (a silver nut 20 inside), middle 16 (a silver washer 21 inside), right 17; red box front right 18; yellow tray front left 19 (a small blue padlock 22 inside). -->
<semantic_map frame="robot">
  <object id="1" name="nut" color="silver" shape="cylinder" x="0.290" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="nut" color="black" shape="cylinder" x="0.290" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="nut" color="silver" shape="cylinder" x="0.290" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="nut" color="silver" shape="cylinder" x="0.290" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="nut" color="black" shape="cylinder" x="0.290" y="-0.240" z="0.6450" size="0.040"/>
  <object id="6" name="bolt" color="silver" shape="cylinder" x="0.430" y="0.260" z="0.6850" size="0.120"/>
  <object id="7" name="bolt" color="silver" shape="cylinder" x="0.430" y="0.120" z="0.6600" size="0.070"/>
  <object id="8" name="bolt" color="black" shape="cylinder" x="0.430" y="-0.010" z="0.6600" size="0.070"/>
  <object id="9" name="washer" color="silver" shape="cylinder" x="0.430" y="-0.140" z="0.6475" size="0.045"/>
  <object id="10" name="washer" color="black" shape="cylinder" x="0.430" y="-0.260" z="0.6475" size="0.045"/>
  <object id="11" name="padlock" color="red" shape="box" x="0.580" y="0.200" z="0.6700" size="0.090"/>
  <object id="12" name="padlock" color="red" shape="box" x="0.580" y="0.060" z="0.6550" size="0.060"/>
  <object id="13" name="padlock" color="blue" shape="box" x="0.580" y="-0.080" z="0.6550" size="0.060"/>
  <object id="14" name="hinge" color="silver" shape="box" x="0.580" y="-0.230" z="0.6750" size="0.100"/>
  <object id="15" name="bucket" color="grey" shape="cylinder" x="0.800" y="0.400" z="0.6500" size="0.220"/>
  <object id="16" name="bucket" color="grey" shape="cylinder" x="0.800" y="0.000" z="0.6500" size="0.220"/>
  <object id="17" name="bucket" color="grey" shape="cylinder" x="0.800" y="-0.400" z="0.6500" size="0.220"/>
  <object id="18" name="box" color="red" shape="box" x="0.350" y="-0.570" z="0.6500" size="0.260"/>
  <object id="19" name="tray" color="yellow" shape="box" x="0.360" y="0.570" z="0.6500" size="0.260"/>
  <object id="20" name="nut" color="silver" shape="cylinder" x="0.790" y="0.420" z="0.6450" size="0.040"/>
  <object id="21" name="washer" color="silver" shape="cylinder" x="0.810" y="-0.010" z="0.6475" size="0.045"/>
  <object id="22" name="padlock" color="blue" shape="box" x="0.350" y="0.560" z="0.6550" size="0.060"/>
</semantic_map>
