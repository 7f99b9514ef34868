<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 24: stationery shop counter, crowded (16 loose). Front row 6 markers black/red/black/blue/red/black (one size, even row); row 2 black staplers big 7 / small 8, small red stapler 9, erasers pink/white; row 3 rulers yellow/blue, red notebooks big 14 / small 15, small green notebook 16. TWO BLUE TRAYS on the right, front (17) and back (18), same y; black box front left (19); red bin back left (20) holding a black marker 21 and a pink eraser 22. -->
<semantic_map frame="robot">
  <object id="1" name="marker" color="black" shape="cylinder" x="0.300" y="0.300" z="0.6900" size="0.130"/>
  <object id="2" name="marker" color="red" shape="cylinder" x="0.300" y="0.180" z="0.6900" size="0.130"/>
  <object id="3" name="marker" color="black" shape="cylinder" x="0.300" y="0.060" z="0.6900" size="0.130"/>
  <object id="4" name="marker" color="blue" shape="cylinder" x="0.300" y="-0.060" z="0.6900" size="0.130"/>
  <object id="5" name="marker" color="red" shape="cylinder" x="0.300" y="-0.180" z="0.6900" size="0.130"/>
  <object id="6" name="marker" color="black" shape="cylinder" x="0.300" y="-0.300" z="0.6900" size="0.130"/>
  <object id="7" name="stapler" color="black" shape="box" x="0.450" y="0.260" z="0.7100" size="0.170"/>
  <object id="8" name="stapler" color="black" shape="box" x="0.450" y="0.110" z="0.6800" size="0.110"/>
  <object id="9" name="stapler" color="red" shape="box" x="0.450" y="-0.040" z="0.6800" size="0.110"/>
  <object id="10" name="eraser" color="pink" shape="box" x="0.450" y="-0.180" z="0.6500" size="0.050"/>
  <object id="11" name="eraser" color="white" shape="box" x="0.450" y="-0.300" z="0.6500" size="0.050"/>
  <object id="12" name="ruler" color="yellow" shape="box" x="0.610" y="0.250" z="0.7750" size="0.300"/>
  <object id="13" name="ruler" color="blue" shape="box" x="0.610" y="0.080" z="0.7750" size="0.300"/>
  <object id="14" name="notebook" color="red" shape="box" x="0.610" y="-0.080" z="0.7500" size="0.250"/>
  <object id="15" name="notebook" color="red" shape="box" x="0.610" y="-0.230" z="0.7000" size="0.150"/>
  <object id="16" name="notebook" color="green" shape="box" x="0.610" y="-0.380" z="0.7000" size="0.150"/>
  <object id="17" name="tray" color="blue" shape="box" x="0.320" y="-0.540" z="0.6500" size="0.300"/>
  <object id="18" name="tray" color="blue" shape="box" x="0.760" y="-0.540" z="0.6500" size="0.300"/>
  <object id="19" name="box" color="black" shape="box" x="0.380" y="0.550" z="0.6500" size="0.260"/>
  <object id="20" name="bin" color="red" shape="cylinder" x="0.780" y="0.420" z="0.6500" size="0.260"/>
  <object id="21" name="marker" color="black" shape="cylinder" x="0.760" y="0.390" z="0.6900" size="0.130"/>
  <object id="22" name="eraser" color="pink" shape="box" x="0.800" y="0.450" z="0.6500" size="0.050"/>
</semantic_map>
