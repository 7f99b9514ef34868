<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out scene "breakfast": Eggs (white/brown, big/small), tomatoes, a cup and a can; boxes left and right, basket at the back. Lemon in the right box, banana in the basket. Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="egg" color="white" shape="ellipsoid" x="0.350" y="0.100" z="0.657" size="0.065"/>
  <object id="2" name="egg" color="brown" shape="ellipsoid" x="0.450" y="0.160" z="0.657" size="0.065"/>
  <object id="3" name="egg" color="brown" shape="ellipsoid" x="0.520" y="0.050" z="0.649" size="0.048"/>
  <object id="4" name="egg" color="white" shape="ellipsoid" x="0.300" y="-0.080" z="0.649" size="0.048"/>
  <object id="5" name="tomato" color="red" shape="sphere" x="0.420" y="-0.050" z="0.665" size="0.080"/>
  <object id="6" name="tomato" color="red" shape="sphere" x="0.550" y="-0.120" z="0.652" size="0.055"/>
  <object id="7" name="tomato" color="green" shape="sphere" x="0.330" y="-0.200" z="0.653" size="0.056"/>
  <object id="8" name="cup" color="blue" shape="cylinder" x="0.600" y="0.220" z="0.670" size="0.090"/>
  <object id="9" name="can" color="red" shape="cylinder" x="0.600" y="-0.020" z="0.685" size="0.120"/>
  <object id="10" name="box" color="brown" shape="box" x="0.400" y="0.420" z="0.650" size="0.280"/>
  <object id="11" name="box" color="brown" shape="box" x="0.430" y="-0.440" z="0.650" size="0.280"/>
  <object id="12" name="basket" color="brown" shape="box" x="0.800" y="0.000" z="0.650" size="0.260"/>
  <object id="13" name="lemon" color="yellow" shape="ellipsoid" x="0.440" y="-0.430" z="0.660" size="0.070"/>
  <object id="14" name="banana" color="yellow" shape="cylinder" x="0.810" y="-0.020" z="0.715" size="0.180"/>
</semantic_map>
