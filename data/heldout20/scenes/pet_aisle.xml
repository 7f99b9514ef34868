<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="tin" color="yellow" shape="cylinder" x="0.300" y="0.220" z="0.675" size="0.100"/>
  <object id="2" name="tin" color="yellow" shape="cylinder" x="0.300" y="0.100" z="0.660" size="0.070"/>
  <object id="3" name="tin" color="green" shape="cylinder" x="0.300" y="-0.020" z="0.660" size="0.070"/>
  <object id="4" name="tin" color="red" shape="cylinder" x="0.300" y="-0.140" z="0.675" size="0.100"/>
  <object id="5" name="net" color="green" shape="other" x="0.450" y="0.230" z="0.750" size="0.250"/>
  <object id="6" name="net" color="blue" shape="other" x="0.450" y="0.080" z="0.750" size="0.250"/>
  <object id="7" name="bone" color="white" shape="other" x="0.450" y="-0.060" z="0.700" size="0.150"/>
  <object id="8" name="mouse" color="grey" shape="other" x="0.450" y="-0.190" z="0.665" size="0.080"/>
  <object id="9" name="rope" color="red" shape="other" x="0.600" y="0.180" z="0.725" size="0.200"/>
  <object id="10" name="brush" color="black" shape="other" x="0.600" y="0.050" z="0.715" size="0.180"/>
  <object id="11" name="filter" color="black" shape="box" x="0.600" y="-0.090" z="0.685" size="0.120"/>
  <object id="12" name="bowl" color="red" shape="cylinder" x="0.380" y="0.470" z="0.650" size="0.200"/>
  <object id="13" name="bowl" color="blue" shape="cylinder" x="0.380" y="-0.450" z="0.650" size="0.200"/>
  <object id="14" name="basket" color="green" shape="box" x="0.800" y="-0.050" z="0.650" size="0.280"/>
  <object id="15" name="tin" color="green" shape="cylinder" x="0.390" y="-0.440" z="0.660" size="0.070"/>
  <object id="16" name="mouse" color="grey" shape="other" x="0.810" y="-0.060" z="0.665" size="0.080"/>
</semantic_map>
