<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 46: a photographer's gear desk. Front row 5 batteries silver 1 / black 2 / silver 3 / black 4 / black 5; row 2 lenses big black 6 / small black 7 / small white 8, red strap 9; row 3 cards blue 10 / red 11 / blue 12, silver filter 13; back row caps black 14 / white 15. TWO GREY BOXES at the back, same x, left 16 / right 17; black tray front left 18 holding a silver battery 20 and a blue card 21; red basket front right 19. -->
<semantic_map frame="robot">
  <object id="1" name="battery" color="silver" shape="cylinder" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="battery" color="black" shape="cylinder" x="0.300" y="0.130" z="0.6500" size="0.050"/>
  <object id="3" name="battery" color="silver" shape="cylinder" x="0.300" y="0.020" z="0.6500" size="0.050"/>
  <object id="4" name="battery" color="black" shape="cylinder" x="0.300" y="-0.090" z="0.6500" size="0.050"/>
  <object id="5" name="battery" color="black" shape="cylinder" x="0.300" y="-0.200" z="0.6500" size="0.050"/>
  <object id="6" name="lens" color="black" shape="cylinder" x="0.450" y="0.220" z="0.6750" size="0.100"/>
  <object id="7" name="lens" color="black" shape="cylinder" x="0.450" y="0.080" z="0.6550" size="0.060"/>
  <object id="8" name="lens" color="white" shape="cylinder" x="0.450" y="-0.050" z="0.6550" size="0.060"/>
  <object id="9" name="strap" color="red" shape="box" x="0.450" y="-0.180" z="0.6700" size="0.090"/>
  <object id="10" name="card" color="blue" shape="box" x="0.600" y="0.200" z="0.6425" size="0.035"/>
  <object id="11" name="card" color="red" shape="box" x="0.600" y="0.080" z="0.6425" size="0.035"/>
  <object id="12" name="card" color="blue" shape="box" x="0.600" y="-0.040" z="0.6425" size="0.035"/>
  <object id="13" name="filter" color="silver" shape="cylinder" x="0.600" y="-0.160" z="0.6600" size="0.070"/>
  <object id="14" name="cap" color="black" shape="cylinder" x="0.740" y="0.050" z="0.6525" size="0.055"/>
  <object id="15" name="cap" color="white" shape="cylinder" x="0.740" y="-0.100" z="0.6525" size="0.055"/>
  <object id="16" name="box" color="grey" shape="box" x="0.840" y="0.350" z="0.6500" size="0.220"/>
  <object id="17" name="box" color="grey" shape="box" x="0.840" y="-0.350" z="0.6500" size="0.220"/>
  <object id="18" name="tray" color="black" shape="box" x="0.330" y="0.480" z="0.6500" size="0.200"/>
  <object id="19" name="basket" color="red" shape="box" x="0.320" y="-0.460" z="0.6500" size="0.220"/>
  <object id="20" name="battery" color="silver" shape="cylinder" x="0.330" y="0.480" z="0.6500" size="0.050"/>
  <object id="21" name="card" color="blue" shape="box" x="0.360" y="0.450" z="0.6425" size="0.035"/>
</semantic_map>
