<?xml version="1.0" encoding="utf-8"?>
<!-- held-out set 3: Oranges (big, small) beside an orange cup and an orange ball, a lemon, a lime, a green (unripe) and a yellow banana; an orange basket on the left, a brown basket on the right, a white box at the back; an orange in the right basket, a lemon in the box.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="orange" color="orange" shape="sphere" x="0.350" y="0.130" z="0.670" size="0.090"/>
  <object id="2" name="orange" color="orange" shape="sphere" x="0.480" y="0.130" z="0.657" size="0.065"/>
  <object id="3" name="cup" color="orange" shape="cylinder" x="0.350" y="-0.010" z="0.665" size="0.080"/>
  <object id="4" name="ball" color="orange" shape="sphere" x="0.480" y="-0.010" z="0.660" size="0.070"/>
  <object id="5" name="lemon" color="yellow" shape="ellipsoid" x="0.330" y="-0.170" z="0.662" size="0.075"/>
  <object id="6" name="lime" color="green" shape="sphere" x="0.470" y="-0.170" z="0.652" size="0.055"/>
  <object id="7" name="banana" color="green" shape="cylinder" x="0.600" y="0.180" z="0.645" size="0.180"/>
  <object id="8" name="banana" color="yellow" shape="cylinder" x="0.600" y="-0.120" z="0.645" size="0.180"/>
  <object id="9" name="basket" color="orange" shape="box" x="0.400" y="0.420" z="0.650" size="0.280"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.400" y="-0.440" z="0.650" size="0.280"/>
  <object id="11" name="box" color="white" shape="box" x="0.760" y="0.020" z="0.650" size="0.240"/>
  <object id="12" name="orange" color="orange" shape="sphere" x="0.390" y="-0.460" z="0.660" size="0.070"/>
  <object id="13" name="lemon" color="yellow" shape="ellipsoid" x="0.750" y="0.050" z="0.662" size="0.075"/>
</semantic_map>
