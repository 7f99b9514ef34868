<?xml version="1.0" encoding="utf-8"?>
<!-- Kitchen counter: three pears (two green of different sizes, one big yellow), two peaches, four
     tomatoes (one big red, two small red, one small green), a bin on the left and a tray on the
     right. A potato lies in the bin, a carrot on the tray. Tests destinations with different
     names (bin vs tray: no location needed), colour and size inside one name, and contents.
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="pear"   color="green"  shape="sphere"   x="0.400" y="0.100"  z="0.673" size="0.095"/>
  <object id="2"  name="pear"   color="green"  shape="sphere"   x="0.520" y="0.180"  z="0.660" size="0.070"/>
  <object id="3"  name="pear"   color="yellow" shape="sphere"   x="0.350" y="-0.050" z="0.670" size="0.090"/>
  <object id="4"  name="peach"  color="pink"   shape="sphere"   x="0.460" y="0.000"  z="0.663" size="0.075"/>
  <object id="5"  name="peach"  color="pink"   shape="sphere"   x="0.600" y="0.080"  z="0.663" size="0.075"/>
  <object id="6"  name="tomato" color="red"    shape="sphere"   x="0.330" y="0.200"  z="0.668" size="0.085"/>
  <object id="7"  name="tomato" color="red"    shape="sphere"   x="0.450" y="-0.160" z="0.655" size="0.060"/>
  <object id="8"  name="tomato" color="red"    shape="sphere"   x="0.580" y="-0.080" z="0.655" size="0.060"/>
  <object id="9"  name="tomato" color="green"  shape="sphere"   x="0.680" y="-0.220" z="0.655" size="0.060"/>
  <object id="10" name="bin"    color="gray"   shape="cylinder" x="0.350" y="0.420"  z="0.700" size="0.260"/>
  <object id="11" name="tray"   color="white"  shape="box"      x="0.450" y="-0.420" z="0.635" size="0.300"/>
  <object id="12" name="potato" color="brown"  shape="sphere"   x="0.360" y="0.400"  z="0.660" size="0.080"/>
  <object id="13" name="carrot" color="orange" shape="cylinder" x="0.470" y="-0.440" z="0.650" size="0.150"/>
</semantic_map>
