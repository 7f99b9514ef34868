<?xml version="1.0" encoding="utf-8"?>
<!-- held-out set 3: A 2x2 block of plums, three limes on a diagonal, tomatoes (big red, small red, small green = unripe), a red apple; a bin on the left, a tray on the right, a bucket at the back; an onion in the bin, a lime on the tray.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="plum" color="purple" shape="sphere" x="0.360" y="0.160" z="0.655" size="0.060"/>
  <object id="2" name="plum" color="purple" shape="sphere" x="0.360" y="0.000" z="0.655" size="0.060"/>
  <object id="3" name="plum" color="purple" shape="sphere" x="0.500" y="0.160" z="0.655" size="0.060"/>
  <object id="4" name="plum" color="purple" shape="sphere" x="0.500" y="0.000" z="0.655" size="0.060"/>
  <object id="5" name="lime" color="green" shape="sphere" x="0.300" y="-0.100" z="0.652" size="0.055"/>
  <object id="6" name="lime" color="green" shape="sphere" x="0.420" y="-0.180" z="0.652" size="0.055"/>
  <object id="7" name="lime" color="green" shape="sphere" x="0.560" y="-0.260" z="0.652" size="0.055"/>
  <object id="8" name="tomato" color="red" shape="sphere" x="0.630" y="0.100" z="0.670" size="0.090"/>
  <object id="9" name="tomato" color="green" shape="sphere" x="0.640" y="-0.070" z="0.657" size="0.065"/>
  <object id="10" name="tomato" color="red" shape="sphere" x="0.290" y="0.260" z="0.657" size="0.065"/>
  <object id="11" name="apple" color="red" shape="sphere" x="0.600" y="0.290" z="0.665" size="0.080"/>
  <object id="12" name="bin" color="grey" shape="box" x="0.450" y="0.470" z="0.650" size="0.260"/>
  <object id="13" name="tray" color="black" shape="box" x="0.400" y="-0.470" z="0.650" size="0.300"/>
  <object id="14" name="bucket" color="blue" shape="box" x="0.800" y="0.080" z="0.650" size="0.240"/>
  <object id="15" name="onion" color="yellow" shape="sphere" x="0.460" y="0.480" z="0.662" size="0.075"/>
  <object id="16" name="lime" color="green" shape="sphere" x="0.410" y="-0.450" z="0.652" size="0.055"/>
</semantic_map>
