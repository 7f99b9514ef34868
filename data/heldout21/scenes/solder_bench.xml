<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 21: electronics workbench. Front row 4 diodes red/black/red/red (even); row 2 relays big blue, small blue, small black + red probe; row 3 two black transistors, silver solder, blue potentiometer. TWO BLACK BOXES on the left, front (13) and back (14), same y; red box front right (15); grey tray back right (16) holding a red diode 17 and a black transistor 18. -->
<semantic_map frame="robot">
  <object id="1" name="diode" color="red" shape="cylinder" x="0.300" y="0.210" z="0.6500" size="0.050"/>
  <object id="2" name="diode" color="black" shape="cylinder" x="0.300" y="0.070" z="0.6500" size="0.050"/>
  <object id="3" name="diode" color="red" shape="cylinder" x="0.300" y="-0.070" z="0.6500" size="0.050"/>
  <object id="4" name="diode" color="red" shape="cylinder" x="0.300" y="-0.210" z="0.6500" size="0.050"/>
  <object id="5" name="relay" color="blue" shape="box" x="0.460" y="0.230" z="0.6650" size="0.080"/>
  <object id="6" name="relay" color="blue" shape="box" x="0.460" y="0.090" z="0.6500" size="0.050"/>
  <object id="7" name="relay" color="black" shape="box" x="0.460" y="-0.050" z="0.6500" size="0.050"/>
  <object id="8" name="probe" color="red" shape="cylinder" x="0.460" y="-0.200" z="0.7000" size="0.150"/>
  <object id="9" name="transistor" color="black" shape="box" x="0.620" y="0.200" z="0.6450" size="0.040"/>
  <object id="10" name="transistor" color="black" shape="box" x="0.620" y="0.050" z="0.6450" size="0.040"/>
  <object id="11" name="solder" color="silver" shape="cylinder" x="0.620" y="-0.100" z="0.6700" size="0.090"/>
  <object id="12" name="potentiometer" color="blue" shape="cylinder" x="0.620" y="-0.250" z="0.6550" size="0.060"/>
  <object id="13" name="box" color="black" shape="box" x="0.360" y="0.510" z="0.6500" size="0.220"/>
  <object id="14" name="box" color="black" shape="box" x="0.720" y="0.510" z="0.6500" size="0.220"/>
  <object id="15" name="box" color="red" shape="box" x="0.380" y="-0.520" z="0.6500" size="0.240"/>
  <object id="16" name="tray" color="grey" shape="box" x="0.790" y="-0.400" z="0.6500" size="0.280"/>
  <object id="17" name="diode" color="red" shape="cylinder" x="0.770" y="-0.380" z="0.6500" size="0.050"/>
  <object id="18" name="transistor" color="black" shape="box" x="0.820" y="-0.430" z="0.6450" size="0.040"/>
</semantic_map>
