<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 12: Camping table: front row of 5 carabiners (orange, blue, orange, purple, blue); row 2 green lanterns big/small, blue mug, grey mug; row 3 compass, whistle, rope. TWO GREY BUCKETS, left (13) and right (14); green box at the back holds a blue carabiner (16) and a yellow whistle (17). -->
<semantic_map frame="robot">
  <object id="1" name="carabiner" color="orange" shape="torus" x="0.280" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="carabiner" color="blue" shape="torus" x="0.280" y="0.120" z="0.6650" size="0.080"/>
  <object id="3" name="carabiner" color="orange" shape="torus" x="0.280" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="carabiner" color="purple" shape="torus" x="0.280" y="-0.120" z="0.6650" size="0.080"/>
  <object id="5" name="carabiner" color="blue" shape="torus" x="0.280" y="-0.240" z="0.6650" size="0.080"/>
  <object id="6" name="lantern" color="green" shape="cylinder" x="0.440" y="0.230" z="0.7050" size="0.160"/>
  <object id="7" name="lantern" color="green" shape="cylinder" x="0.440" y="0.080" z="0.6750" size="0.100"/>
  <object id="8" name="mug" color="blue" shape="cylinder" x="0.440" y="-0.070" z="0.6750" size="0.100"/>
  <object id="9" name="mug" color="grey" shape="cylinder" x="0.440" y="-0.220" z="0.6750" size="0.100"/>
  <object id="10" name="compass" color="silver" shape="cylinder" x="0.600" y="0.150" z="0.6600" size="0.070"/>
  <object id="11" name="whistle" color="yellow" shape="cylinder" x="0.600" y="0.000" z="0.6550" size="0.060"/>
  <object id="12" name="rope" color="red" shape="torus" x="0.600" y="-0.160" z="0.7250" size="0.200"/>
  <object id="13" name="bucket" color="grey" shape="box" x="0.350" y="0.560" z="0.6500" size="0.240"/>
  <object id="14" name="bucket" color="grey" shape="box" x="0.350" y="-0.560" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="green" shape="box" x="0.800" y="0.020" z="0.6500" size="0.280"/>
  <object id="16" name="carabiner" color="blue" shape="torus" x="0.790" y="0.050" z="0.6650" size="0.080"/>
  <object id="17" name="whistle" color="yellow" shape="cylinder" x="0.820" y="-0.020" z="0.6550" size="0.060"/>
</semantic_map>
