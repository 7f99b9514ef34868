<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 35: children's art table, crowded front row of 6 beads red/yellow/red/blue/yellow/red (even, one size); row 2 playdough big red 7 / small red 8 / small blue 9, black inkpad, black charcoal; back row straws purple/yellow (long), red tassel. TWO GREEN TRAYS on the right, front (15) and back (16); yellow bucket front left (17) holding an orange straw 21; red box back left (18) holding a blue bead 19 and a small red playdough 20. -->
<semantic_map frame="robot">
  <object id="1" name="bead" color="red" shape="sphere" x="0.290" y="0.250" z="0.6400" size="0.030"/>
  <object id="2" name="bead" color="yellow" shape="sphere" x="0.290" y="0.150" z="0.6400" size="0.030"/>
  <object id="3" name="bead" color="red" shape="sphere" x="0.290" y="0.050" z="0.6400" size="0.030"/>
  <object id="4" name="bead" color="blue" shape="sphere" x="0.290" y="-0.050" z="0.6400" size="0.030"/>
  <object id="5" name="bead" color="yellow" shape="sphere" x="0.290" y="-0.150" z="0.6400" size="0.030"/>
  <object id="6" name="bead" color="red" shape="sphere" x="0.290" y="-0.250" z="0.6400" size="0.030"/>
  <object id="7" name="playdough" color="red" shape="cylinder" x="0.440" y="0.250" z="0.6750" size="0.100"/>
  <object id="8" name="playdough" color="red" shape="cylinder" x="0.440" y="0.110" z="0.6600" size="0.070"/>
  <object id="9" name="playdough" color="blue" shape="cylinder" x="0.440" y="-0.020" z="0.6600" size="0.070"/>
  <object id="10" name="inkpad" color="black" shape="box" x="0.440" y="-0.170" z="0.6750" size="0.100"/>
  <object id="11" name="charcoal" color="black" shape="box" x="0.440" y="-0.310" z="0.6650" size="0.080"/>
  <object id="12" name="straw" color="purple" shape="cylinder" x="0.600" y="0.180" z="0.6950" size="0.140"/>
  <object id="13" name="straw" color="yellow" shape="cylinder" x="0.600" y="-0.010" z="0.6950" size="0.140"/>
  <object id="14" name="tassel" color="red" shape="box" x="0.600" y="-0.180" z="0.6700" size="0.090"/>
  <object id="15" name="tray" color="green" shape="box" x="0.360" y="-0.500" z="0.6500" size="0.240"/>
  <object id="16" name="tray" color="green" shape="box" x="0.760" y="-0.460" z="0.6500" size="0.240"/>
  <object id="17" name="bucket" color="yellow" shape="cylinder" x="0.360" y="0.500" z="0.6500" size="0.220"/>
  <object id="18" name="box" color="red" shape="box" x="0.760" y="0.440" z="0.6500" size="0.220"/>
  <object id="19" name="bead" color="blue" shape="sphere" x="0.730" y="0.410" z="0.6400" size="0.030"/>
  <object id="20" name="playdough" color="red" shape="cylinder" x="0.790" y="0.470" z="0.6600" size="0.070"/>
  <object id="21" name="straw" color="orange" shape="cylinder" x="0.360" y="0.500" z="0.6950" size="0.140"/>
</semantic_map>
