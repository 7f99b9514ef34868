<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="block" color="red" shape="cube" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="block" color="blue" shape="cube" x="0.300" y="0.080" z="0.6500" size="0.050"/>
  <object id="3" name="block" color="red" shape="cube" x="0.300" y="-0.080" z="0.6500" size="0.050"/>
  <object id="4" name="block" color="yellow" shape="cube" x="0.300" y="-0.240" z="0.6500" size="0.050"/>
  <object id="5" name="ball" color="red" shape="sphere" x="0.470" y="0.220" z="0.6700" size="0.090"/>
  <object id="6" name="ball" color="red" shape="sphere" x="0.470" y="0.070" z="0.6550" size="0.060"/>
  <object id="7" name="ball" color="green" shape="sphere" x="0.470" y="-0.080" z="0.6550" size="0.060"/>
  <object id="8" name="ball" color="blue" shape="sphere" x="0.470" y="-0.230" z="0.6700" size="0.090"/>
  <object id="9" name="block" color="green" shape="cube" x="0.600" y="0.150" z="0.6500" size="0.050"/>
  <object id="10" name="ball" color="yellow" shape="sphere" x="0.700" y="-0.040" z="0.6550" size="0.060"/>
  <object id="11" name="box" color="yellow" shape="box" x="0.340" y="0.550" z="0.6500" size="0.280"/>
  <object id="12" name="bin" color="blue" shape="cylinder" x="0.340" y="-0.550" z="0.6500" size="0.280"/>
  <object id="13" name="bowl" color="white" shape="cylinder" x="0.700" y="-0.050" z="0.6500" size="0.200"/>
</semantic_map>
