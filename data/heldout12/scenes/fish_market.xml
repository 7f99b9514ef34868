<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 12: Fish market, crowded (16 loose): front row 4 mackerels (silver, silver, blue, silver) + 2 white clams; row 2 red crabs big/small, brown crab small, 2 pink squids; row 3 red lobster, grey oyster, black eel, purple octopus, pink salmon. White box (left) and WHITE bucket (right); blue tray at the back holds a silver mackerel (20) and a small red crab (21). -->
<semantic_map frame="robot">
  <object id="1" name="mackerel" color="silver" shape="box" x="0.260" y="0.300" z="0.7350" size="0.220"/>
  <object id="2" name="mackerel" color="silver" shape="box" x="0.260" y="0.180" z="0.7350" size="0.220"/>
  <object id="3" name="mackerel" color="blue" shape="box" x="0.260" y="0.060" z="0.7350" size="0.220"/>
  <object id="4" name="mackerel" color="silver" shape="box" x="0.260" y="-0.060" z="0.7350" size="0.220"/>
  <object id="5" name="clam" color="white" shape="sphere" x="0.260" y="-0.180" z="0.6550" size="0.060"/>
  <object id="6" name="clam" color="white" shape="sphere" x="0.260" y="-0.300" z="0.6550" size="0.060"/>
  <object id="7" name="crab" color="red" shape="box" x="0.420" y="0.280" z="0.7050" size="0.160"/>
  <object id="8" name="crab" color="red" shape="box" x="0.420" y="0.140" z="0.6750" size="0.100"/>
  <object id="9" name="crab" color="brown" shape="box" x="0.420" y="0.000" z="0.6750" size="0.100"/>
  <object id="10" name="squid" color="pink" shape="cylinder" x="0.420" y="-0.140" z="0.7150" size="0.180"/>
  <object id="11" name="squid" color="pink" shape="cylinder" x="0.420" y="-0.280" z="0.7150" size="0.180"/>
  <object id="12" name="lobster" color="red" shape="box" x="0.580" y="0.240" z="0.7550" size="0.260"/>
  <object id="13" name="oyster" color="grey" shape="sphere" x="0.580" y="0.100" z="0.6650" size="0.080"/>
  <object id="14" name="eel" color="black" shape="cylinder" x="0.580" y="-0.040" z="0.7750" size="0.300"/>
  <object id="15" name="octopus" color="purple" shape="sphere" x="0.580" y="-0.180" z="0.7250" size="0.200"/>
  <object id="16" name="salmon" color="pink" shape="box" x="0.580" y="-0.320" z="0.7750" size="0.300"/>
  <object id="17" name="box" color="white" shape="box" x="0.350" y="0.620" z="0.6500" size="0.260"/>
  <object id="18" name="bucket" color="white" shape="box" x="0.350" y="-0.620" z="0.6500" size="0.240"/>
  <object id="19" name="tray" color="blue" shape="box" x="0.820" y="0.040" z="0.6500" size="0.300"/>
  <object id="20" name="mackerel" color="silver" shape="box" x="0.800" y="0.080" z="0.7350" size="0.220"/>
  <object id="21" name="crab" color="red" shape="box" x="0.850" y="-0.010" z="0.6750" size="0.100"/>
</semantic_map>
