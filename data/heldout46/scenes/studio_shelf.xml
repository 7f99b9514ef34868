<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 46: a photo studio's prop table. Front row 4 cables black 1 / white 2 / black 3 / grey 4; row 2 of six: flashes big black 5 / small black 6 / small white 7, straps red 8 / blue 9, grey tripod 10; row 3 filters red 11 / grey 12 / red 13, black strap 14. THREE BROWN BASKETS in a line at the back, left 15 (holding a red filter 19 and a grey cable 20), middle 16 (holding a small white flash 21), right 17 (empty); white box front left 18. -->
<semantic_map frame="robot">
  <object id="1" name="cable" color="black" shape="box" x="0.300" y="0.210" z="0.6550" size="0.060"/>
  <object id="2" name="cable" color="white" shape="box" x="0.300" y="0.100" z="0.6550" size="0.060"/>
  <object id="3" name="cable" color="black" shape="box" x="0.300" y="-0.010" z="0.6550" size="0.060"/>
  <object id="4" name="cable" color="grey" shape="box" x="0.300" y="-0.120" z="0.6550" size="0.060"/>
  <object id="5" name="flash" color="black" shape="box" x="0.460" y="0.300" z="0.6800" size="0.110"/>
  <object id="6" name="flash" color="black" shape="box" x="0.460" y="0.180" z="0.6600" size="0.070"/>
  <object id="7" name="flash" color="white" shape="box" x="0.460" y="0.060" z="0.6600" size="0.070"/>
  <object id="8" name="strap" color="red" shape="box" x="0.460" y="-0.060" z="0.6700" size="0.090"/>
  <object id="9" name="strap" color="blue" shape="box" x="0.460" y="-0.180" z="0.6700" size="0.090"/>
  <object id="10" name="tripod" color="grey" shape="box" x="0.460" y="-0.300" z="0.7050" size="0.160"/>
  <object id="11" name="filter" color="red" shape="cylinder" x="0.600" y="0.150" z="0.6550" size="0.060"/>
  <object id="12" name="filter" color="grey" shape="cylinder" x="0.600" y="0.030" z="0.6550" size="0.060"/>
  <object id="13" name="filter" color="red" shape="cylinder" x="0.600" y="-0.100" z="0.6550" size="0.060"/>
  <object id="14" name="strap" color="black" shape="box" x="0.600" y="-0.210" z="0.6700" size="0.090"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.820" y="0.400" z="0.6500" size="0.200"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.820" y="0.000" z="0.6500" size="0.200"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.820" y="-0.400" z="0.6500" size="0.200"/>
  <object id="18" name="box" color="white" shape="box" x="0.320" y="0.460" z="0.6500" size="0.200"/>
  <object id="19" name="filter" color="red" shape="cylinder" x="0.820" y="0.400" z="0.6550" size="0.060"/>
  <object id="20" name="cable" color="grey" shape="box" x="0.840" y="0.370" z="0.6550" size="0.060"/>
  <object id="21" name="flash" color="white" shape="box" x="0.820" y="0.005" z="0.6600" size="0.070"/>
</semantic_map>
