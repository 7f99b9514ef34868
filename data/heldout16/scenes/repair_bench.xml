<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 16: Electronics repair bench, crowded (16 loose): front row of 4 chips (black, black, green, black; one size) and a red fuse; row 2 capacitors big blue 6 / small blue 7 / small black 8, a blue resistor, a white fuse; row 3 black and white cables, red soldering iron; back multimeter, charger, speaker. Two grey trays (left 17 with a green chip 20 inside; back 19 with a red fuse 21 inside), black bin (right). -->
<semantic_map frame="robot">
  <object id="1" name="chip" color="black" shape="box" x="0.290" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="chip" color="black" shape="box" x="0.290" y="0.130" z="0.6450" size="0.040"/>
  <object id="3" name="chip" color="green" shape="box" x="0.290" y="0.010" z="0.6450" size="0.040"/>
  <object id="4" name="chip" color="black" shape="box" x="0.290" y="-0.110" z="0.6450" size="0.040"/>
  <object id="5" name="fuse" color="red" shape="cylinder" x="0.340" y="-0.260" z="0.6400" size="0.030"/>
  <object id="6" name="capacitor" color="blue" shape="cylinder" x="0.420" y="0.240" z="0.6550" size="0.060"/>
  <object id="7" name="capacitor" color="blue" shape="cylinder" x="0.420" y="0.120" z="0.6425" size="0.035"/>
  <object id="8" name="capacitor" color="black" shape="cylinder" x="0.420" y="0.000" z="0.6425" size="0.035"/>
  <object id="9" name="resistor" color="blue" shape="cylinder" x="0.420" y="-0.120" z="0.6400" size="0.030"/>
  <object id="10" name="fuse" color="white" shape="cylinder" x="0.440" y="-0.250" z="0.6400" size="0.030"/>
  <object id="11" name="cable" color="black" shape="cylinder" x="0.560" y="0.220" z="0.7000" size="0.150"/>
  <object id="12" name="cable" color="white" shape="cylinder" x="0.560" y="0.060" z="0.7000" size="0.150"/>
  <object id="13" name="iron" color="red" shape="cylinder" x="0.560" y="-0.110" z="0.7250" size="0.200"/>
  <object id="14" name="multimeter" color="yellow" shape="box" x="0.690" y="0.180" z="0.6950" size="0.140"/>
  <object id="15" name="charger" color="white" shape="box" x="0.690" y="0.000" z="0.6600" size="0.070"/>
  <object id="16" name="speaker" color="black" shape="box" x="0.690" y="-0.220" z="0.6750" size="0.100"/>
  <object id="17" name="tray" color="grey" shape="box" x="0.400" y="0.470" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="black" shape="cylinder" x="0.400" y="-0.490" z="0.6500" size="0.260"/>
  <object id="19" name="tray" color="grey" shape="box" x="0.840" y="0.050" z="0.6500" size="0.240"/>
  <object id="20" name="chip" color="green" shape="box" x="0.410" y="0.480" z="0.6450" size="0.040"/>
  <object id="21" name="fuse" color="red" shape="cylinder" x="0.830" y="0.060" z="0.6400" size="0.030"/>
</semantic_map>
