<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="shrimp" color="pink" shape="cylinder" x="0.300" y="0.210" z="0.665" size="0.080"/>
  <object id="2" name="shrimp" color="grey" shape="cylinder" x="0.300" y="0.090" z="0.665" size="0.080"/>
  <object id="3" name="shrimp" color="pink" shape="cylinder" x="0.300" y="-0.030" z="0.665" size="0.080"/>
  <object id="4" name="shrimp" color="pink" shape="cylinder" x="0.300" y="-0.150" z="0.665" size="0.080"/>
  <object id="5" name="lime" color="green" shape="sphere" x="0.300" y="-0.270" z="0.655" size="0.060"/>
  <object id="6" name="scallop" color="white" shape="cylinder" x="0.430" y="0.220" z="0.675" size="0.100"/>
  <object id="7" name="scallop" color="white" shape="cylinder" x="0.430" y="0.100" z="0.657" size="0.065"/>
  <object id="8" name="mussel" color="black" shape="cylinder" x="0.430" y="-0.020" z="0.660" size="0.070"/>
  <object id="9" name="mussel" color="black" shape="cylinder" x="0.430" y="-0.140" z="0.660" size="0.070"/>
  <object id="10" name="lemon" color="yellow" shape="sphere" x="0.430" y="-0.260" z="0.662" size="0.075"/>
  <object id="11" name="salmon" color="orange" shape="box" x="0.570" y="0.200" z="0.735" size="0.220"/>
  <object id="12" name="sardine" color="silver" shape="cylinder" x="0.570" y="0.040" z="0.695" size="0.140"/>
  <object id="13" name="sardine" color="silver" shape="cylinder" x="0.570" y="-0.080" z="0.695" size="0.140"/>
  <object id="14" name="trout" color="silver" shape="cylinder" x="0.570" y="-0.210" z="0.750" size="0.250"/>
  <object id="15" name="clam" color="white" shape="sphere" x="0.580" y="-0.360" z="0.650" size="0.050"/>
  <object id="16" name="scallop" color="white" shape="cylinder" x="0.310" y="0.330" z="0.657" size="0.065"/>
  <object id="17" name="bucket" color="blue" shape="cylinder" x="0.420" y="0.480" z="0.650" size="0.260"/>
  <object id="18" name="bucket" color="blue" shape="cylinder" x="0.400" y="-0.520" z="0.650" size="0.260"/>
  <object id="19" name="tray" color="white" shape="box" x="0.780" y="0.000" z="0.650" size="0.300"/>
  <object id="20" name="shrimp" color="pink" shape="cylinder" x="0.770" y="0.030" z="0.665" size="0.080"/>
  <object id="21" name="mussel" color="black" shape="cylinder" x="0.800" y="-0.060" z="0.660" size="0.070"/>
</semantic_map>
