<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out set 2: a vegetable stall. Robot frame (REP 103): x forward, y left, z up. Tomatoes: one big red (1), two small red (2, 3), one small green (4). Three carrots on the table (5-7), one more in the crate (16). One big (8) and two small (9, 10) potatoes. Onions: yellow (11), purple (12), another yellow one in the bowl (17). Crate on the left (13), bucket on the right (14), bowl at the back (15). -->
<semantic_map frame="robot">
  <object id="1" name="tomato" color="red" shape="sphere" x="0.350" y="0.050" z="0.667" size="0.085"/>
  <object id="2" name="tomato" color="red" shape="sphere" x="0.280" y="0.160" z="0.655" size="0.060"/>
  <object id="3" name="tomato" color="red" shape="sphere" x="0.480" y="0.120" z="0.655" size="0.060"/>
  <object id="4" name="tomato" color="green" shape="sphere" x="0.420" y="-0.050" z="0.655" size="0.060"/>
  <object id="5" name="carrot" color="orange" shape="cylinder" x="0.550" y="-0.150" z="0.705" size="0.160"/>
  <object id="6" name="carrot" color="orange" shape="cylinder" x="0.660" y="0.000" z="0.705" size="0.160"/>
  <object id="7" name="carrot" color="orange" shape="cylinder" x="0.250" y="-0.200" z="0.705" size="0.160"/>
  <object id="8" name="potato" color="brown" shape="ellipsoid" x="0.600" y="0.200" z="0.675" size="0.100"/>
  <object id="9" name="potato" color="brown" shape="ellipsoid" x="0.280" y="-0.050" z="0.657" size="0.065"/>
  <object id="10" name="potato" color="brown" shape="ellipsoid" x="0.500" y="-0.280" z="0.657" size="0.065"/>
  <object id="11" name="onion" color="yellow" shape="sphere" x="0.720" y="0.160" z="0.662" size="0.075"/>
  <object id="12" name="onion" color="purple" shape="sphere" x="0.360" y="-0.120" z="0.662" size="0.075"/>
  <object id="13" name="crate" color="brown" shape="box" x="0.400" y="0.450" z="0.675" size="0.300"/>
  <object id="14" name="bucket" color="blue" shape="cylinder" x="0.400" y="-0.450" z="0.705" size="0.260"/>
  <object id="15" name="bowl" color="white" shape="cylinder" x="0.850" y="-0.050" z="0.660" size="0.200"/>
  <object id="16" name="carrot" color="orange" shape="cylinder" x="0.420" y="0.470" z="0.720" size="0.160"/>
  <object id="17" name="onion" color="yellow" shape="sphere" x="0.850" y="-0.040" z="0.677" size="0.075"/>
</semantic_map>
