<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pen" color="red" shape="cylinder" x="0.300" y="0.240" z="0.6950" size="0.140"/>
  <object id="2" name="pen" color="blue" shape="cylinder" x="0.300" y="0.120" z="0.6950" size="0.140"/>
  <object id="3" name="pen" color="black" shape="cylinder" x="0.300" y="0.000" z="0.6950" size="0.140"/>
  <object id="4" name="pen" color="blue" shape="cylinder" x="0.300" y="-0.120" z="0.6950" size="0.140"/>
  <object id="5" name="pen" color="green" shape="cylinder" x="0.300" y="-0.240" z="0.6950" size="0.140"/>
  <object id="6" name="eraser" color="pink" shape="box" x="0.450" y="0.200" z="0.6550" size="0.060"/>
  <object id="7" name="eraser" color="pink" shape="box" x="0.450" y="0.050" z="0.6450" size="0.040"/>
  <object id="8" name="eraser" color="white" shape="box" x="0.450" y="-0.100" z="0.6450" size="0.040"/>
  <object id="9" name="stapler" color="black" shape="box" x="0.450" y="-0.250" z="0.7000" size="0.150"/>
  <object id="10" name="pencil" color="yellow" shape="cylinder" x="0.600" y="0.150" z="0.7100" size="0.170"/>
  <object id="11" name="pencil" color="red" shape="cylinder" x="0.600" y="-0.050" z="0.7100" size="0.170"/>
  <object id="12" name="eraser" color="green" shape="box" x="0.780" y="0.010" z="0.6450" size="0.040"/>
  <object id="13" name="box" color="blue" shape="box" x="0.780" y="0.400" z="0.6500" size="0.220"/>
  <object id="14" name="box" color="black" shape="box" x="0.780" y="0.000" z="0.6500" size="0.220"/>
  <object id="15" name="box" color="red" shape="box" x="0.780" y="-0.400" z="0.6500" size="0.220"/>
</semantic_map>
