<?xml version="1.0" encoding="utf-8"?>
<!-- held-out set 3: Two rows of three apples (front row red, back row green with one big), red tomatoes on the front right, a kiwi; a brown basket on the left, green baskets on the right and at the back; a plum in the left basket, an egg in the back basket.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.340" y="0.160" z="0.657" size="0.065"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.340" y="0.020" z="0.657" size="0.065"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.340" y="-0.140" z="0.657" size="0.065"/>
  <object id="4" name="apple" color="green" shape="sphere" x="0.490" y="0.160" z="0.657" size="0.065"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.490" y="0.020" z="0.670" size="0.090"/>
  <object id="6" name="apple" color="green" shape="sphere" x="0.490" y="-0.140" z="0.657" size="0.065"/>
  <object id="7" name="tomato" color="red" shape="sphere" x="0.300" y="-0.290" z="0.660" size="0.070"/>
  <object id="8" name="tomato" color="red" shape="sphere" x="0.440" y="-0.300" z="0.660" size="0.070"/>
  <object id="9" name="kiwi" color="brown" shape="sphere" x="0.580" y="-0.260" z="0.655" size="0.060"/>
  <object id="10" name="basket" color="brown" shape="box" x="0.420" y="0.440" z="0.650" size="0.300"/>
  <object id="11" name="basket" color="green" shape="box" x="0.420" y="-0.500" z="0.650" size="0.300"/>
  <object id="12" name="basket" color="green" shape="box" x="0.740" y="0.000" z="0.650" size="0.260"/>
  <object id="13" name="plum" color="purple" shape="sphere" x="0.430" y="0.470" z="0.652" size="0.055"/>
  <object id="14" name="egg" color="white" shape="ellipsoid" x="0.720" y="0.040" z="0.652" size="0.055"/>
</semantic_map>
