<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 46: a darkroom bench. Front row 4 films yellow 1 / black 2 / yellow 3 / yellow 4; row 2 bottles big brown 5 / small brown 6 / small white 7, red timer 8; row 3 clips red 9 / red 10 / black 11, grey thermometer 12. TWO WHITE TRAYS on a diagonal, front left 13 / back right 14; black box back left 15 holding a yellow film 17 and a red clip 18; blue bin front right 16. -->
<semantic_map frame="robot">
  <object id="1" name="film" color="yellow" shape="cylinder" x="0.310" y="0.210" z="0.6450" size="0.040"/>
  <object id="2" name="film" color="black" shape="cylinder" x="0.310" y="0.090" z="0.6450" size="0.040"/>
  <object id="3" name="film" color="yellow" shape="cylinder" x="0.310" y="-0.030" z="0.6450" size="0.040"/>
  <object id="4" name="film" color="yellow" shape="cylinder" x="0.310" y="-0.150" z="0.6450" size="0.040"/>
  <object id="5" name="bottle" color="brown" shape="cylinder" x="0.470" y="0.250" z="0.6950" size="0.140"/>
  <object id="6" name="bottle" color="brown" shape="cylinder" x="0.470" y="0.110" z="0.6650" size="0.080"/>
  <object id="7" name="bottle" color="white" shape="cylinder" x="0.470" y="-0.030" z="0.6650" size="0.080"/>
  <object id="8" name="timer" color="red" shape="box" x="0.470" y="-0.170" z="0.6600" size="0.070"/>
  <object id="9" name="clip" color="red" shape="box" x="0.620" y="0.180" z="0.6450" size="0.040"/>
  <object id="10" name="clip" color="red" shape="box" x="0.620" y="0.060" z="0.6450" size="0.040"/>
  <object id="11" name="clip" color="black" shape="box" x="0.620" y="-0.060" z="0.6450" size="0.040"/>
  <object id="12" name="thermometer" color="grey" shape="cylinder" x="0.620" y="-0.190" z="0.7000" size="0.150"/>
  <object id="13" name="tray" color="white" shape="box" x="0.330" y="0.470" z="0.6500" size="0.220"/>
  <object id="14" name="tray" color="white" shape="box" x="0.800" y="-0.380" z="0.6500" size="0.220"/>
  <object id="15" name="box" color="black" shape="box" x="0.800" y="0.360" z="0.6500" size="0.200"/>
  <object id="16" name="bin" color="blue" shape="box" x="0.320" y="-0.440" z="0.6500" size="0.220"/>
  <object id="17" name="film" color="yellow" shape="cylinder" x="0.800" y="0.360" z="0.6450" size="0.040"/>
  <object id="18" name="clip" color="red" shape="box" x="0.820" y="0.330" z="0.6450" size="0.040"/>
</semantic_map>
