<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 37: garden potting bench. Front row 6 pansies purple/yellow/purple/white/purple/yellow (even row); row 2 marigolds big orange 7 / small orange 8 / small yellow 9, red secateurs 10; row 3 green stakes 11, 12, blue kneeler 13; green aloe 14 alone at the back. Green tray front left (15) holding a white pansy 19 and a small orange marigold 20; orange box front right (16); TWO BLACK BUCKETS at the back, left (17, holding a yellow pansy 21) and right (18). -->
<semantic_map frame="robot">
  <object id="1" name="pansy" color="purple" shape="flower" x="0.300" y="0.275" z="0.6600" size="0.070"/>
  <object id="2" name="pansy" color="yellow" shape="flower" x="0.300" y="0.165" z="0.6600" size="0.070"/>
  <object id="3" name="pansy" color="purple" shape="flower" x="0.300" y="0.055" z="0.6600" size="0.070"/>
  <object id="4" name="pansy" color="white" shape="flower" x="0.300" y="-0.055" z="0.6600" size="0.070"/>
  <object id="5" name="pansy" color="purple" shape="flower" x="0.300" y="-0.165" z="0.6600" size="0.070"/>
  <object id="6" name="pansy" color="yellow" shape="flower" x="0.300" y="-0.275" z="0.6600" size="0.070"/>
  <object id="7" name="marigold" color="orange" shape="flower" x="0.450" y="0.240" z="0.6850" size="0.120"/>
  <object id="8" name="marigold" color="orange" shape="flower" x="0.450" y="0.090" z="0.6650" size="0.080"/>
  <object id="9" name="marigold" color="yellow" shape="flower" x="0.450" y="-0.060" z="0.6650" size="0.080"/>
  <object id="10" name="secateurs" color="red" shape="box" x="0.450" y="-0.230" z="0.7050" size="0.160"/>
  <object id="11" name="stake" color="green" shape="cylinder" x="0.620" y="0.270" z="0.7250" size="0.200"/>
  <object id="12" name="stake" color="green" shape="cylinder" x="0.620" y="0.070" z="0.7250" size="0.200"/>
  <object id="13" name="kneeler" color="blue" shape="box" x="0.620" y="-0.130" z="0.7150" size="0.180"/>
  <object id="14" name="aloe" color="green" shape="cylinder" x="0.760" y="-0.050" z="0.6850" size="0.120"/>
  <object id="15" name="tray" color="green" shape="box" x="0.330" y="0.530" z="0.6500" size="0.280"/>
  <object id="16" name="box" color="orange" shape="box" x="0.340" y="-0.520" z="0.6500" size="0.240"/>
  <object id="17" name="bucket" color="black" shape="cylinder" x="0.760" y="0.460" z="0.6500" size="0.260"/>
  <object id="18" name="bucket" color="black" shape="cylinder" x="0.760" y="-0.460" z="0.6500" size="0.260"/>
  <object id="19" name="pansy" color="white" shape="flower" x="0.300" y="0.500" z="0.6600" size="0.070"/>
  <object id="20" name="marigold" color="orange" shape="flower" x="0.370" y="0.570" z="0.6650" size="0.080"/>
  <object id="21" name="pansy" color="yellow" shape="flower" x="0.760" y="0.460" z="0.6600" size="0.070"/>
</semantic_map>
