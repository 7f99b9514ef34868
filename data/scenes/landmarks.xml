<?xml version="1.0" encoding="utf-8"?>
<!-- Things told by a landmark (issue 9): two red cups either side of a blue cup, a pear in
     front of and a pear behind the bowl, a lemon between two red apples, a green apple by the
     basket; the bowl and the basket are the containers. -->
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.350" y="0.130" z="0.665" size="0.080"/>
  <object id="2" name="cup" color="blue" shape="cylinder" x="0.350" y="0.000" z="0.665" size="0.080"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.350" y="-0.130" z="0.665" size="0.080"/>
  <object id="4" name="pear" color="yellow" shape="sphere" x="0.250" y="0.420" z="0.660" size="0.080"/>
  <object id="5" name="pear" color="green" shape="sphere" x="0.580" y="0.420" z="0.660" size="0.080"/>
  <object id="6" name="apple" color="red" shape="sphere" x="0.560" y="0.080" z="0.660" size="0.075"/>
  <object id="7" name="lemon" color="yellow" shape="ellipsoid" x="0.560" y="-0.040" z="0.655" size="0.070"/>
  <object id="8" name="apple" color="red" shape="sphere" x="0.560" y="-0.160" z="0.660" size="0.075"/>
  <object id="9" name="apple" color="green" shape="sphere" x="0.300" y="-0.290" z="0.660" size="0.075"/>
  <object id="10" name="bowl" color="white" shape="cylinder" x="0.420" y="0.420" z="0.650" size="0.220"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.470" y="-0.400" z="0.650" size="0.300"/>
</semantic_map>
