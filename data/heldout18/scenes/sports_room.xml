<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 18: sports equipment room, crowded (15 loose): front row 5 cones orange/yellow/orange/blue/orange; row 2 dumbbells black big, black small, red small + 2 white shuttlecocks; row 3 stopwatch, red headband, black kneepad, white baseball, black puck. TWO GREEN BINS left (16) and right (17) at the same x; brown basket at the back (18) holding a baseball 19 and a shuttlecock 20. -->
<semantic_map frame="robot">
  <object id="1" name="cone" color="orange" shape="cone" x="0.300" y="0.260" z="0.7000" size="0.150"/>
  <object id="2" name="cone" color="yellow" shape="cone" x="0.300" y="0.130" z="0.7000" size="0.150"/>
  <object id="3" name="cone" color="orange" shape="cone" x="0.300" y="0.000" z="0.7000" size="0.150"/>
  <object id="4" name="cone" color="blue" shape="cone" x="0.300" y="-0.130" z="0.7000" size="0.150"/>
  <object id="5" name="cone" color="orange" shape="cone" x="0.300" y="-0.260" z="0.7000" size="0.150"/>
  <object id="6" name="dumbbell" color="black" shape="cylinder" x="0.450" y="0.250" z="0.7250" size="0.200"/>
  <object id="7" name="dumbbell" color="black" shape="cylinder" x="0.450" y="0.100" z="0.6900" size="0.130"/>
  <object id="8" name="dumbbell" color="red" shape="cylinder" x="0.450" y="-0.040" z="0.6900" size="0.130"/>
  <object id="9" name="shuttlecock" color="white" shape="cone" x="0.450" y="-0.180" z="0.6650" size="0.080"/>
  <object id="10" name="shuttlecock" color="white" shape="cone" x="0.450" y="-0.300" z="0.6650" size="0.080"/>
  <object id="11" name="stopwatch" color="silver" shape="cylinder" x="0.600" y="0.240" z="0.6550" size="0.060"/>
  <object id="12" name="headband" color="red" shape="torus" x="0.600" y="0.080" z="0.6850" size="0.120"/>
  <object id="13" name="kneepad" color="black" shape="box" x="0.600" y="-0.080" z="0.7150" size="0.180"/>
  <object id="14" name="baseball" color="white" shape="sphere" x="0.600" y="-0.230" z="0.6625" size="0.075"/>
  <object id="15" name="puck" color="black" shape="cylinder" x="0.600" y="-0.360" z="0.6630" size="0.076"/>
  <object id="16" name="bin" color="green" shape="cylinder" x="0.400" y="0.560" z="0.6500" size="0.260"/>
  <object id="17" name="bin" color="green" shape="cylinder" x="0.400" y="-0.560" z="0.6500" size="0.260"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.810" y="0.020" z="0.6500" size="0.300"/>
  <object id="19" name="baseball" color="white" shape="sphere" x="0.790" y="0.060" z="0.6625" size="0.075"/>
  <object id="20" name="shuttlecock" color="white" shape="cone" x="0.830" y="-0.030" z="0.6650" size="0.080"/>
</semantic_map>
