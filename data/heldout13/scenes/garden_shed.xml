<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="padlock" color="red" shape="box" x="0.300" y="0.240" z="0.655" size="0.060"/>
  <object id="2" name="padlock" color="silver" shape="box" x="0.300" y="0.120" z="0.655" size="0.060"/>
  <object id="3" name="padlock" color="red" shape="box" x="0.300" y="0.000" z="0.655" size="0.060"/>
  <object id="4" name="padlock" color="silver" shape="box" x="0.300" y="-0.120" z="0.655" size="0.060"/>
  <object id="5" name="padlock" color="silver" shape="box" x="0.300" y="-0.240" z="0.655" size="0.060"/>
  <object id="6" name="sprayer" color="green" shape="cylinder" x="0.440" y="0.230" z="0.725" size="0.200"/>
  <object id="7" name="sprayer" color="green" shape="cylinder" x="0.440" y="0.110" z="0.690" size="0.130"/>
  <object id="8" name="sprayer" color="white" shape="cylinder" x="0.440" y="-0.010" z="0.690" size="0.130"/>
  <object id="9" name="hook" color="black" shape="irregular" x="0.440" y="-0.130" z="0.665" size="0.080"/>
  <object id="10" name="hook" color="black" shape="irregular" x="0.440" y="-0.250" z="0.665" size="0.080"/>
  <object id="11" name="funnel" color="orange" shape="cone" x="0.580" y="0.220" z="0.680" size="0.110"/>
  <object id="12" name="funnel" color="green" shape="cone" x="0.580" y="0.100" z="0.680" size="0.110"/>
  <object id="13" name="torch" color="yellow" shape="cylinder" x="0.580" y="-0.020" z="0.700" size="0.150"/>
  <object id="14" name="gnome" color="red" shape="irregular" x="0.580" y="-0.140" z="0.705" size="0.160"/>
  <object id="15" name="torch" color="black" shape="cylinder" x="0.580" y="-0.260" z="0.700" size="0.150"/>
  <object id="16" name="bucket" color="green" shape="cylinder" x="0.400" y="0.470" z="0.650" size="0.260"/>
  <object id="17" name="bucket" color="green" shape="cylinder" x="0.400" y="-0.480" z="0.650" size="0.260"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.810" y="0.015" z="0.650" size="0.300"/>
  <object id="19" name="sprayer" color="white" shape="cylinder" x="0.790" y="0.040" z="0.690" size="0.130"/>
  <object id="20" name="padlock" color="red" shape="box" x="0.820" y="-0.050" z="0.655" size="0.060"/>
</semantic_map>
