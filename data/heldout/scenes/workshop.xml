<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out scene "workshop": Non-fruit things and two apples: cups, cans, balls; three bins (left, middle at the back, right). Blue block in the middle bin; right bin empty. Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="cup" color="red" shape="cylinder" x="0.380" y="0.150" z="0.675" size="0.100"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.480" y="0.050" z="0.660" size="0.070"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.330" y="-0.120" z="0.660" size="0.070"/>
  <object id="4" name="can" color="green" shape="cylinder" x="0.560" y="-0.080" z="0.685" size="0.120"/>
  <object id="5" name="can" color="silver" shape="cylinder" x="0.470" y="0.250" z="0.685" size="0.120"/>
  <object id="6" name="ball" color="yellow" shape="sphere" x="0.300" y="0.020" z="0.657" size="0.065"/>
  <object id="7" name="ball" color="orange" shape="sphere" x="0.520" y="-0.200" z="0.657" size="0.065"/>
  <object id="8" name="apple" color="red" shape="sphere" x="0.600" y="0.120" z="0.670" size="0.090"/>
  <object id="9" name="apple" color="red" shape="sphere" x="0.340" y="0.280" z="0.657" size="0.065"/>
  <object id="10" name="bin" color="grey" shape="box" x="0.400" y="0.450" z="0.650" size="0.240"/>
  <object id="11" name="bin" color="grey" shape="box" x="0.780" y="0.020" z="0.650" size="0.240"/>
  <object id="12" name="bin" color="grey" shape="box" x="0.400" y="-0.420" z="0.650" size="0.240"/>
  <object id="13" name="block" color="blue" shape="box" x="0.790" y="0.040" z="0.650" size="0.050"/>
</semantic_map>
