<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 33: gardening seed-tray table (en). Front row 5 plant tags white/yellow/white/white/yellow; row 2 peat pellets big brown 6 / small brown 7 / small black 8, green sapling 9; row 3 misters green 10 / white 11, white cloche 12. TWO BLACK TRAYS on the left, front (13) and back (14); white basket front right (15, empty); green bucket back right (16) holding a small brown pellet 17 and a white tag 18. -->
<semantic_map frame="robot">
  <object id="1" name="tag" color="white" shape="box" x="0.290" y="0.250" z="0.6650" size="0.080"/>
  <object id="2" name="tag" color="yellow" shape="box" x="0.290" y="0.125" z="0.6650" size="0.080"/>
  <object id="3" name="tag" color="white" shape="box" x="0.290" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="tag" color="white" shape="box" x="0.290" y="-0.125" z="0.6650" size="0.080"/>
  <object id="5" name="tag" color="yellow" shape="box" x="0.290" y="-0.250" z="0.6650" size="0.080"/>
  <object id="6" name="pellet" color="brown" shape="cylinder" x="0.440" y="0.230" z="0.6600" size="0.070"/>
  <object id="7" name="pellet" color="brown" shape="cylinder" x="0.440" y="0.100" z="0.6475" size="0.045"/>
  <object id="8" name="pellet" color="black" shape="cylinder" x="0.440" y="-0.030" z="0.6475" size="0.045"/>
  <object id="9" name="sapling" color="green" shape="cone" x="0.440" y="-0.190" z="0.7000" size="0.150"/>
  <object id="10" name="mister" color="green" shape="cylinder" x="0.590" y="0.200" z="0.7000" size="0.150"/>
  <object id="11" name="mister" color="white" shape="cylinder" x="0.590" y="0.060" z="0.7000" size="0.150"/>
  <object id="12" name="cloche" color="white" shape="sphere" x="0.590" y="-0.110" z="0.7150" size="0.180"/>
  <object id="13" name="tray" color="black" shape="box" x="0.325" y="0.505" z="0.6500" size="0.260"/>
  <object id="14" name="tray" color="black" shape="box" x="0.760" y="0.500" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="white" shape="box" x="0.330" y="-0.530" z="0.6500" size="0.240"/>
  <object id="16" name="bucket" color="green" shape="cylinder" x="0.770" y="-0.450" z="0.6500" size="0.240"/>
  <object id="17" name="pellet" color="brown" shape="cylinder" x="0.750" y="-0.430" z="0.6475" size="0.045"/>
  <object id="18" name="tag" color="white" shape="box" x="0.790" y="-0.470" z="0.6650" size="0.080"/>
</semantic_map>
