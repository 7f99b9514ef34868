<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 43: a child's bike on the bench. Front row 3 horns red/yellow/red + orange streamer 4; row 2 shifters big black 5 / small black 6 / small grey 7, silver spindle 8; row 3 mudguards black 9 / green 10, orange pannier 11; back: yellow flag 12. Pink bin front left (13) holding a red horn 17 and an orange streamer 18; TWO ORANGE BOXES at the back, left (14) and right (15); grey tray front right (16). -->
<semantic_map frame="robot">
  <object id="1" name="horn" color="red" shape="cylinder" x="0.290" y="0.220" z="0.6650" size="0.080"/>
  <object id="2" name="horn" color="yellow" shape="cylinder" x="0.290" y="0.080" z="0.6650" size="0.080"/>
  <object id="3" name="horn" color="red" shape="cylinder" x="0.290" y="-0.060" z="0.6650" size="0.080"/>
  <object id="4" name="streamer" color="orange" shape="box" x="0.290" y="-0.210" z="0.6850" size="0.120"/>
  <object id="5" name="shifter" color="black" shape="box" x="0.450" y="0.230" z="0.6850" size="0.120"/>
  <object id="6" name="shifter" color="black" shape="box" x="0.450" y="0.090" z="0.6650" size="0.080"/>
  <object id="7" name="shifter" color="grey" shape="box" x="0.450" y="-0.050" z="0.6650" size="0.080"/>
  <object id="8" name="spindle" color="silver" shape="cylinder" x="0.450" y="-0.200" z="0.6750" size="0.100"/>
  <object id="9" name="mudguard" color="black" shape="box" x="0.625" y="0.210" z="0.7250" size="0.200"/>
  <object id="10" name="mudguard" color="green" shape="box" x="0.625" y="-0.020" z="0.7250" size="0.200"/>
  <object id="11" name="pannier" color="orange" shape="box" x="0.625" y="-0.250" z="0.7150" size="0.180"/>
  <object id="12" name="flag" color="yellow" shape="box" x="0.800" y="0.060" z="0.7050" size="0.160"/>
  <object id="13" name="bin" color="pink" shape="cylinder" x="0.360" y="0.550" z="0.6500" size="0.260"/>
  <object id="14" name="box" color="orange" shape="box" x="0.790" y="0.400" z="0.6500" size="0.250"/>
  <object id="15" name="box" color="orange" shape="box" x="0.790" y="-0.410" z="0.6500" size="0.250"/>
  <object id="16" name="tray" color="grey" shape="box" x="0.370" y="-0.545" z="0.6500" size="0.280"/>
  <object id="17" name="horn" color="red" shape="cylinder" x="0.340" y="0.520" z="0.6650" size="0.080"/>
  <object id="18" name="streamer" color="orange" shape="box" x="0.390" y="0.580" z="0.6850" size="0.120"/>
</semantic_map>
