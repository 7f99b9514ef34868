<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 37: bakery counter (crowded, 15 loose). Front row 5 meringues pink/white/yellow/pink/pink; row 2 cakes big brown 6 / small brown 7 / small white 8, silver tongs 9; row 3 yellow madeleines 10, 11, brown crumpet 12, yellow strudel 13; back row flapjacks brown 14 / yellow 15. Silver tray front left (16); TWO WHITE BOXES on the right at the same y, front (17) and back (18, holding a pink meringue 22); brown basket back left (19) holding a crumpet 20 and a madeleine 21. -->
<semantic_map frame="robot">
  <object id="1" name="meringue" color="pink" shape="sphere" x="0.300" y="0.260" z="0.6550" size="0.060"/>
  <object id="2" name="meringue" color="white" shape="sphere" x="0.300" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="meringue" color="yellow" shape="sphere" x="0.300" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="meringue" color="pink" shape="sphere" x="0.300" y="-0.130" z="0.6550" size="0.060"/>
  <object id="5" name="meringue" color="pink" shape="sphere" x="0.300" y="-0.260" z="0.6550" size="0.060"/>
  <object id="6" name="cake" color="brown" shape="cylinder" x="0.450" y="0.250" z="0.7150" size="0.180"/>
  <object id="7" name="cake" color="brown" shape="cylinder" x="0.450" y="0.080" z="0.6800" size="0.110"/>
  <object id="8" name="cake" color="white" shape="cylinder" x="0.450" y="-0.070" z="0.6800" size="0.110"/>
  <object id="9" name="tongs" color="silver" shape="box" x="0.450" y="-0.280" z="0.7150" size="0.180"/>
  <object id="10" name="madeleine" color="yellow" shape="box" x="0.600" y="0.240" z="0.6600" size="0.070"/>
  <object id="11" name="madeleine" color="yellow" shape="box" x="0.600" y="0.100" z="0.6600" size="0.070"/>
  <object id="12" name="crumpet" color="brown" shape="cylinder" x="0.600" y="-0.040" z="0.6650" size="0.080"/>
  <object id="13" name="strudel" color="yellow" shape="box" x="0.600" y="-0.200" z="0.7000" size="0.150"/>
  <object id="14" name="flapjack" color="brown" shape="box" x="0.740" y="0.120" z="0.6700" size="0.090"/>
  <object id="15" name="flapjack" color="yellow" shape="box" x="0.740" y="-0.020" z="0.6700" size="0.090"/>
  <object id="16" name="tray" color="silver" shape="box" x="0.330" y="0.530" z="0.6500" size="0.280"/>
  <object id="17" name="box" color="white" shape="box" x="0.340" y="-0.500" z="0.6500" size="0.260"/>
  <object id="18" name="box" color="white" shape="box" x="0.760" y="-0.500" z="0.6500" size="0.260"/>
  <object id="19" name="basket" color="brown" shape="box" x="0.770" y="0.440" z="0.6500" size="0.300"/>
  <object id="20" name="crumpet" color="brown" shape="cylinder" x="0.740" y="0.400" z="0.6650" size="0.080"/>
  <object id="21" name="madeleine" color="yellow" shape="box" x="0.810" y="0.480" z="0.6600" size="0.070"/>
  <object id="22" name="meringue" color="pink" shape="sphere" x="0.760" y="-0.500" z="0.6550" size="0.060"/>
</semantic_map>
