<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 17: fishing tackle: front row of 5 bobbers (red, white, red, white, red), sinkers big/small/small + green and silver lures, reels big/small + yellow lure; two green boxes on the left (front 14, back 15, same y), blue bucket right with a silver lure and a red bobber inside -->
<semantic_map frame="robot">
  <object id="1" name="bobber" color="red" shape="sphere" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="bobber" color="white" shape="sphere" x="0.300" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="bobber" color="red" shape="sphere" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="bobber" color="white" shape="sphere" x="0.300" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="bobber" color="red" shape="sphere" x="0.300" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="sinker" color="grey" shape="sphere" x="0.460" y="0.200" z="0.6500" size="0.050"/>
  <object id="7" name="sinker" color="grey" shape="sphere" x="0.460" y="0.100" z="0.6400" size="0.030"/>
  <object id="8" name="sinker" color="grey" shape="sphere" x="0.460" y="0.000" z="0.6400" size="0.030"/>
  <object id="9" name="lure" color="green" shape="cylinder" x="0.460" y="-0.130" z="0.6700" size="0.090"/>
  <object id="10" name="lure" color="silver" shape="cylinder" x="0.460" y="-0.260" z="0.6700" size="0.090"/>
  <object id="11" name="reel" color="black" shape="cylinder" x="0.620" y="0.180" z="0.6850" size="0.120"/>
  <object id="12" name="reel" color="black" shape="cylinder" x="0.620" y="0.020" z="0.6650" size="0.080"/>
  <object id="13" name="lure" color="yellow" shape="cylinder" x="0.620" y="-0.130" z="0.6700" size="0.090"/>
  <object id="14" name="box" color="green" shape="box" x="0.360" y="0.500" z="0.6500" size="0.260"/>
  <object id="15" name="box" color="green" shape="box" x="0.720" y="0.500" z="0.6500" size="0.260"/>
  <object id="16" name="bucket" color="blue" shape="cylinder" x="0.550" y="-0.520" z="0.6500" size="0.240"/>
  <object id="17" name="lure" color="silver" shape="cylinder" x="0.560" y="-0.500" z="0.6700" size="0.090"/>
  <object id="18" name="bobber" color="red" shape="sphere" x="0.520" y="-0.550" z="0.6500" size="0.050"/>
</semantic_map>
