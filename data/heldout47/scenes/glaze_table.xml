<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 47: a glazing table in a pottery studio, crowded (16 loose) -->
<semantic_map frame="robot">
  <object id="1" name="tile" color="white" shape="box" x="0.300" y="0.270" z="0.6550" size="0.060"/>
  <object id="2" name="tile" color="blue" shape="box" x="0.300" y="0.160" z="0.6550" size="0.060"/>
  <object id="3" name="tile" color="green" shape="box" x="0.300" y="0.050" z="0.6550" size="0.060"/>
  <object id="4" name="tile" color="blue" shape="box" x="0.300" y="-0.110" z="0.6550" size="0.060"/>
  <object id="5" name="tile" color="blue" shape="box" x="0.300" y="-0.220" z="0.6550" size="0.060"/>
  <object id="6" name="jar" color="white" shape="cylinder" x="0.440" y="0.260" z="0.6700" size="0.090"/>
  <object id="7" name="jar" color="white" shape="cylinder" x="0.440" y="0.130" z="0.6525" size="0.055"/>
  <object id="8" name="jar" color="green" shape="cylinder" x="0.440" y="0.000" z="0.6525" size="0.055"/>
  <object id="9" name="rib" color="brown" shape="box" x="0.440" y="-0.130" z="0.6750" size="0.100"/>
  <object id="10" name="sponge" color="yellow" shape="box" x="0.440" y="-0.260" z="0.6650" size="0.080"/>
  <object id="11" name="brush" color="red" shape="cylinder" x="0.580" y="0.220" z="0.7000" size="0.150"/>
  <object id="12" name="brush" color="black" shape="cylinder" x="0.580" y="0.070" z="0.7000" size="0.150"/>
  <object id="13" name="brush" color="red" shape="cylinder" x="0.580" y="-0.080" z="0.7000" size="0.150"/>
  <object id="14" name="trimmer" color="silver" shape="box" x="0.580" y="-0.230" z="0.6900" size="0.130"/>
  <object id="15" name="pitcher" color="white" shape="cylinder" x="0.725" y="0.115" z="0.6850" size="0.120"/>
  <object id="16" name="sponge" color="green" shape="box" x="0.725" y="-0.055" z="0.6650" size="0.080"/>
  <object id="17" name="bucket" color="grey" shape="box" x="0.335" y="0.505" z="0.6500" size="0.250"/>
  <object id="18" name="bucket" color="grey" shape="box" x="0.785" y="0.465" z="0.6500" size="0.250"/>
  <object id="19" name="tray" color="white" shape="box" x="0.775" y="-0.455" z="0.6500" size="0.260"/>
  <object id="20" name="box" color="green" shape="box" x="0.340" y="-0.495" z="0.6500" size="0.240"/>
  <object id="21" name="tile" color="blue" shape="box" x="0.755" y="-0.435" z="0.6550" size="0.060"/>
  <object id="22" name="jar" color="white" shape="cylinder" x="0.795" y="-0.490" z="0.6525" size="0.055"/>
</semantic_map>
