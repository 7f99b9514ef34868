<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 41: electronics repair bench. Front row 4 LEDs red/green/red/yellow (one size, even); row 2 knobs big black 5 / small black 6 / small silver 7, black buzzer 8, red switch 9; row 3 silver motors big 10 / small 11 / small 12, blue spudger 13; row 4 sensors green 14 / blue 15. TWO BLACK BOXES at the front, left (16) and right (17), same x; blue tray back left (18) holding a red LED 20 and a small black knob 21; white bin back right (19, empty). -->
<semantic_map frame="robot">
  <object id="1" name="led" color="red" shape="cylinder" x="0.290" y="0.210" z="0.6450" size="0.040"/>
  <object id="2" name="led" color="green" shape="cylinder" x="0.290" y="0.070" z="0.6450" size="0.040"/>
  <object id="3" name="led" color="red" shape="cylinder" x="0.290" y="-0.070" z="0.6450" size="0.040"/>
  <object id="4" name="led" color="yellow" shape="cylinder" x="0.290" y="-0.210" z="0.6450" size="0.040"/>
  <object id="5" name="knob" color="black" shape="cylinder" x="0.440" y="0.260" z="0.6600" size="0.070"/>
  <object id="6" name="knob" color="black" shape="cylinder" x="0.440" y="0.130" z="0.6475" size="0.045"/>
  <object id="7" name="knob" color="silver" shape="cylinder" x="0.440" y="0.000" z="0.6475" size="0.045"/>
  <object id="8" name="buzzer" color="black" shape="cylinder" x="0.440" y="-0.130" z="0.6550" size="0.060"/>
  <object id="9" name="switch" color="red" shape="box" x="0.440" y="-0.260" z="0.6500" size="0.050"/>
  <object id="10" name="motor" color="silver" shape="cylinder" x="0.590" y="0.230" z="0.6850" size="0.120"/>
  <object id="11" name="motor" color="silver" shape="cylinder" x="0.590" y="0.090" z="0.6650" size="0.080"/>
  <object id="12" name="motor" color="silver" shape="cylinder" x="0.590" y="-0.050" z="0.6650" size="0.080"/>
  <object id="13" name="spudger" color="blue" shape="box" x="0.590" y="-0.210" z="0.7000" size="0.150"/>
  <object id="14" name="sensor" color="green" shape="box" x="0.730" y="0.080" z="0.6500" size="0.050"/>
  <object id="15" name="sensor" color="blue" shape="box" x="0.730" y="-0.070" z="0.6500" size="0.050"/>
  <object id="16" name="box" color="black" shape="box" x="0.345" y="0.532" z="0.6500" size="0.260"/>
  <object id="17" name="box" color="black" shape="box" x="0.345" y="-0.532" z="0.6500" size="0.260"/>
  <object id="18" name="tray" color="blue" shape="box" x="0.770" y="0.470" z="0.6500" size="0.300"/>
  <object id="19" name="bin" color="white" shape="cylinder" x="0.770" y="-0.480" z="0.6500" size="0.260"/>
  <object id="20" name="led" color="red" shape="cylinder" x="0.750" y="0.440" z="0.6450" size="0.040"/>
  <object id="21" name="knob" color="black" shape="cylinder" x="0.800" y="0.500" z="0.6475" size="0.045"/>
</semantic_map>
