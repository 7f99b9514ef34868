<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 30: fishing-tackle table. Front row 5 floats red/yellow/red/red/yellow; row 2 reels big black 6 / small black 7 / small silver 8 + grey sinker 9; row 3 lures green/pink/green + yellow jig 13. TWO GREEN BOXES at the back, same x, left (14, holding a pink lure 18 and a red float 19) and right (15); white bucket front right (16, holding a grey sinker 20); orange tray front left (17). -->
<semantic_map frame="robot">
  <object id="1" name="float" color="red" shape="sphere" x="0.300" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="float" color="yellow" shape="sphere" x="0.300" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="float" color="red" shape="sphere" x="0.300" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="float" color="red" shape="sphere" x="0.300" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="float" color="yellow" shape="sphere" x="0.300" y="-0.240" z="0.6450" size="0.040"/>
  <object id="6" name="reel" color="black" shape="cylinder" x="0.450" y="0.250" z="0.6850" size="0.120"/>
  <object id="7" name="reel" color="black" shape="cylinder" x="0.450" y="0.100" z="0.6650" size="0.080"/>
  <object id="8" name="reel" color="silver" shape="cylinder" x="0.450" y="-0.050" z="0.6650" size="0.080"/>
  <object id="9" name="sinker" color="grey" shape="sphere" x="0.450" y="-0.200" z="0.6400" size="0.030"/>
  <object id="10" name="lure" color="green" shape="box" x="0.600" y="0.220" z="0.6600" size="0.070"/>
  <object id="11" name="lure" color="pink" shape="box" x="0.600" y="0.080" z="0.6600" size="0.070"/>
  <object id="12" name="lure" color="green" shape="box" x="0.600" y="-0.060" z="0.6600" size="0.070"/>
  <object id="13" name="jig" color="yellow" shape="box" x="0.600" y="-0.220" z="0.6500" size="0.050"/>
  <object id="14" name="box" color="green" shape="box" x="0.790" y="0.360" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="green" shape="box" x="0.790" y="-0.100" z="0.6500" size="0.240"/>
  <object id="16" name="bucket" color="white" shape="cylinder" x="0.470" y="-0.500" z="0.6500" size="0.260"/>
  <object id="17" name="tray" color="orange" shape="box" x="0.310" y="0.480" z="0.6500" size="0.260"/>
  <object id="18" name="lure" color="pink" shape="box" x="0.780" y="0.340" z="0.6600" size="0.070"/>
  <object id="19" name="float" color="red" shape="sphere" x="0.810" y="0.390" z="0.6450" size="0.040"/>
  <object id="20" name="sinker" color="grey" shape="sphere" x="0.460" y="-0.490" z="0.6400" size="0.030"/>
</semantic_map>
