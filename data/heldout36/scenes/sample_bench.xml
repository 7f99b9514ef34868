<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 36: laboratory sample bench. Front row 4 stoppers black/red/black/black (even row, middle black = 3); row 2 crucibles big white 5 / small white 6 / small grey 7, white pestle 8; row 3 cassettes blue 9 / pink 10 / blue 11, silver stirrer 12. TWO WHITE BOXES front left (13) and front right (14); silver tray at the back (15) holding a pink cassette 17 and a black stopper 18; yellow bin back left (16). -->
<semantic_map frame="robot">
  <object id="1" name="stopper" color="black" shape="cylinder" x="0.300" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="stopper" color="red" shape="cylinder" x="0.300" y="0.110" z="0.6450" size="0.040"/>
  <object id="3" name="stopper" color="black" shape="cylinder" x="0.300" y="-0.030" z="0.6450" size="0.040"/>
  <object id="4" name="stopper" color="black" shape="cylinder" x="0.300" y="-0.170" z="0.6450" size="0.040"/>
  <object id="5" name="crucible" color="white" shape="cylinder" x="0.450" y="0.230" z="0.6700" size="0.090"/>
  <object id="6" name="crucible" color="white" shape="cylinder" x="0.450" y="0.090" z="0.6550" size="0.060"/>
  <object id="7" name="crucible" color="grey" shape="cylinder" x="0.450" y="-0.060" z="0.6550" size="0.060"/>
  <object id="8" name="pestle" color="white" shape="cylinder" x="0.450" y="-0.220" z="0.6850" size="0.120"/>
  <object id="9" name="cassette" color="blue" shape="box" x="0.600" y="0.200" z="0.6450" size="0.040"/>
  <object id="10" name="cassette" color="pink" shape="box" x="0.600" y="0.060" z="0.6450" size="0.040"/>
  <object id="11" name="cassette" color="blue" shape="box" x="0.600" y="-0.080" z="0.6450" size="0.040"/>
  <object id="12" name="stirrer" color="silver" shape="cylinder" x="0.600" y="-0.230" z="0.7000" size="0.150"/>
  <object id="13" name="box" color="white" shape="box" x="0.360" y="0.535" z="0.6500" size="0.260"/>
  <object id="14" name="box" color="white" shape="box" x="0.360" y="-0.535" z="0.6500" size="0.260"/>
  <object id="15" name="tray" color="silver" shape="box" x="0.800" y="-0.050" z="0.6500" size="0.300"/>
  <object id="16" name="bin" color="yellow" shape="cylinder" x="0.780" y="0.450" z="0.6500" size="0.260"/>
  <object id="17" name="cassette" color="pink" shape="box" x="0.780" y="-0.020" z="0.6450" size="0.040"/>
  <object id="18" name="stopper" color="black" shape="cylinder" x="0.830" y="-0.090" z="0.6450" size="0.040"/>
</semantic_map>
