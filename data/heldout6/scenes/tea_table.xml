<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="mug" color="white" shape="cylinder" x="0.320" y="0.240" z="0.6750" size="0.100"/>
  <object id="2" name="mug" color="white" shape="cylinder" x="0.320" y="0.060" z="0.6625" size="0.075"/>
  <object id="3" name="mug" color="blue" shape="cylinder" x="0.320" y="-0.120" z="0.6750" size="0.100"/>
  <object id="4" name="jar" color="brown" shape="cylinder" x="0.520" y="0.260" z="0.6800" size="0.110"/>
  <object id="5" name="jar" color="yellow" shape="cylinder" x="0.520" y="0.080" z="0.6800" size="0.110"/>
  <object id="6" name="strawberry" color="red" shape="cone" x="0.440" y="-0.100" z="0.6450" size="0.040"/>
  <object id="7" name="strawberry" color="red" shape="cone" x="0.440" y="-0.200" z="0.6450" size="0.040"/>
  <object id="8" name="strawberry" color="red" shape="cone" x="0.440" y="-0.300" z="0.6450" size="0.040"/>
  <object id="9" name="plum" color="purple" shape="sphere" x="0.700" y="0.000" z="0.6525" size="0.055"/>
  <object id="10" name="box" color="blue" shape="box" x="0.300" y="0.550" z="0.6500" size="0.260"/>
  <object id="11" name="basket" color="white" shape="box" x="0.300" y="-0.550" z="0.6500" size="0.260"/>
  <object id="12" name="bowl" color="white" shape="cylinder" x="0.700" y="0.000" z="0.6500" size="0.200"/>
</semantic_map>
