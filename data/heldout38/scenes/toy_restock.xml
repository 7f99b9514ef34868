<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 38: toy-shop restocking table. Front row 5 kazoos red/red/yellow/blue/red; row 2 slinkies big silver 6 / small silver 7 / small pink 8, orange boomerang 9; row 3 kaleidoscopes blue 10 / yellow 11, harmonicas silver 12 / red 13. TWO BLUE BINS on the left at the same y, front (14, holding a blue kazoo 20) and back (15); orange tray front right (16); white box back right (17) holding a red kazoo 18 and a small pink slinky 19. -->
<semantic_map frame="robot">
  <object id="1" name="kazoo" color="red" shape="cylinder" x="0.290" y="0.280" z="0.6750" size="0.100"/>
  <object id="2" name="kazoo" color="red" shape="cylinder" x="0.290" y="0.140" z="0.6750" size="0.100"/>
  <object id="3" name="kazoo" color="yellow" shape="cylinder" x="0.290" y="0.000" z="0.6750" size="0.100"/>
  <object id="4" name="kazoo" color="blue" shape="cylinder" x="0.290" y="-0.140" z="0.6750" size="0.100"/>
  <object id="5" name="kazoo" color="red" shape="cylinder" x="0.290" y="-0.280" z="0.6750" size="0.100"/>
  <object id="6" name="slinky" color="silver" shape="cylinder" x="0.450" y="0.220" z="0.6800" size="0.110"/>
  <object id="7" name="slinky" color="silver" shape="cylinder" x="0.450" y="0.080" z="0.6600" size="0.070"/>
  <object id="8" name="slinky" color="pink" shape="cylinder" x="0.450" y="-0.050" z="0.6600" size="0.070"/>
  <object id="9" name="boomerang" color="orange" shape="box" x="0.450" y="-0.230" z="0.7250" size="0.200"/>
  <object id="10" name="kaleidoscope" color="blue" shape="cylinder" x="0.620" y="0.230" z="0.7000" size="0.150"/>
  <object id="11" name="kaleidoscope" color="yellow" shape="cylinder" x="0.620" y="0.060" z="0.7000" size="0.150"/>
  <object id="12" name="harmonica" color="silver" shape="box" x="0.620" y="-0.100" z="0.6850" size="0.120"/>
  <object id="13" name="harmonica" color="red" shape="box" x="0.620" y="-0.260" z="0.6850" size="0.120"/>
  <object id="14" name="bin" color="blue" shape="cylinder" x="0.330" y="0.480" z="0.6500" size="0.240"/>
  <object id="15" name="bin" color="blue" shape="cylinder" x="0.770" y="0.480" z="0.6500" size="0.260"/>
  <object id="16" name="tray" color="orange" shape="box" x="0.340" y="-0.505" z="0.6500" size="0.260"/>
  <object id="17" name="box" color="white" shape="box" x="0.780" y="-0.470" z="0.6500" size="0.280"/>
  <object id="18" name="kazoo" color="red" shape="cylinder" x="0.760" y="-0.440" z="0.6750" size="0.100"/>
  <object id="19" name="slinky" color="pink" shape="cylinder" x="0.810" y="-0.510" z="0.6600" size="0.070"/>
  <object id="20" name="kazoo" color="blue" shape="cylinder" x="0.340" y="0.470" z="0.6750" size="0.100"/>
</semantic_map>
