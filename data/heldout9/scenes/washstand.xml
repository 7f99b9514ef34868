<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 9: Wash stand: front row of 5 toothbrushes; row 2 soaps (big pink, small pink, small green) and yellow sponges big/small; row 3 towel, razor, comb. Two BLUE boxes on the right, one at the front (14) and one at the back (15); a pink bowl on the left holds a green sponge (17) and a white soap (18). -->
<semantic_map frame="robot">
  <object id="1" name="toothbrush" color="blue" shape="cylinder" x="0.300" y="0.250" z="0.7150" size="0.180"/>
  <object id="2" name="toothbrush" color="red" shape="cylinder" x="0.300" y="0.120" z="0.7150" size="0.180"/>
  <object id="3" name="toothbrush" color="blue" shape="cylinder" x="0.300" y="-0.010" z="0.7150" size="0.180"/>
  <object id="4" name="toothbrush" color="green" shape="cylinder" x="0.300" y="-0.140" z="0.7150" size="0.180"/>
  <object id="5" name="toothbrush" color="yellow" shape="cylinder" x="0.300" y="-0.270" z="0.7150" size="0.180"/>
  <object id="6" name="soap" color="pink" shape="box" x="0.450" y="0.230" z="0.6700" size="0.090"/>
  <object id="7" name="soap" color="pink" shape="box" x="0.450" y="0.100" z="0.6550" size="0.060"/>
  <object id="8" name="soap" color="green" shape="box" x="0.450" y="-0.030" z="0.6550" size="0.060"/>
  <object id="9" name="sponge" color="yellow" shape="box" x="0.450" y="-0.180" z="0.6850" size="0.120"/>
  <object id="10" name="sponge" color="yellow" shape="box" x="0.450" y="-0.320" z="0.6650" size="0.080"/>
  <object id="11" name="towel" color="white" shape="box" x="0.620" y="0.180" z="0.7250" size="0.200"/>
  <object id="12" name="razor" color="silver" shape="cylinder" x="0.620" y="-0.040" z="0.7000" size="0.150"/>
  <object id="13" name="comb" color="black" shape="box" x="0.620" y="-0.220" z="0.7000" size="0.150"/>
  <object id="14" name="box" color="blue" shape="box" x="0.330" y="-0.560" z="0.6500" size="0.260"/>
  <object id="15" name="box" color="blue" shape="box" x="0.760" y="-0.480" z="0.6500" size="0.260"/>
  <object id="16" name="bowl" color="pink" shape="cylinder" x="0.420" y="0.560" z="0.6500" size="0.220"/>
  <object id="17" name="sponge" color="green" shape="box" x="0.400" y="0.580" z="0.6650" size="0.080"/>
  <object id="18" name="soap" color="white" shape="box" x="0.450" y="0.530" z="0.6550" size="0.060"/>
</semantic_map>
