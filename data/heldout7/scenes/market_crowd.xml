<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="peach" color="pink" shape="sphere" x="0.280" y="0.240" z="0.6625" size="0.075"/>
  <object id="2" name="peach" color="pink" shape="sphere" x="0.280" y="0.100" z="0.6625" size="0.075"/>
  <object id="3" name="peach" color="pink" shape="sphere" x="0.280" y="-0.040" z="0.6625" size="0.075"/>
  <object id="4" name="peach" color="pink" shape="sphere" x="0.280" y="-0.180" z="0.6625" size="0.075"/>
  <object id="5" name="onion" color="yellow" shape="sphere" x="0.400" y="0.260" z="0.6650" size="0.080"/>
  <object id="6" name="onion" color="purple" shape="sphere" x="0.400" y="0.120" z="0.6650" size="0.080"/>
  <object id="7" name="onion" color="yellow" shape="sphere" x="0.400" y="-0.020" z="0.6650" size="0.080"/>
  <object id="8" name="eggplant" color="purple" shape="ellipsoid" x="0.520" y="0.220" z="0.7250" size="0.200"/>
  <object id="9" name="eggplant" color="purple" shape="ellipsoid" x="0.520" y="0.000" z="0.6950" size="0.140"/>
  <object id="10" name="corn" color="yellow" shape="cylinder" x="0.520" y="-0.220" z="0.7250" size="0.200"/>
  <object id="11" name="corn" color="yellow" shape="cylinder" x="0.640" y="0.280" z="0.7250" size="0.200"/>
  <object id="12" name="roll" color="brown" shape="ellipsoid" x="0.640" y="0.100" z="0.6750" size="0.100"/>
  <object id="13" name="roll" color="brown" shape="ellipsoid" x="0.640" y="-0.060" z="0.6600" size="0.070"/>
  <object id="14" name="cherries" color="red" shape="cluster" x="0.400" y="-0.180" z="0.6550" size="0.060"/>
  <object id="15" name="cherries" color="yellow" shape="cluster" x="0.640" y="-0.240" z="0.6550" size="0.060"/>
  <object id="16" name="plum" color="purple" shape="sphere" x="0.740" y="0.050" z="0.6575" size="0.065"/>
  <object id="19" name="plum" color="green" shape="sphere" x="0.740" y="-0.120" z="0.6575" size="0.065"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.340" y="0.560" z="0.6500" size="0.300"/>
  <object id="18" name="basket" color="purple" shape="box" x="0.340" y="-0.560" z="0.6500" size="0.300"/>
</semantic_map>
