<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="fig" color="purple" shape="sphere" x="0.300" y="0.130" z="0.650" size="0.050"/>
  <object id="2" name="fig" color="green" shape="sphere" x="0.300" y="0.030" z="0.650" size="0.050"/>
  <object id="3" name="apricot" color="orange" shape="sphere" x="0.300" y="-0.070" z="0.650" size="0.050"/>
  <object id="4" name="kumquat" color="orange" shape="sphere" x="0.300" y="-0.170" z="0.645" size="0.040"/>
  <object id="5" name="cup" color="red" shape="cylinder" x="0.300" y="0.260" z="0.660" size="0.070"/>
  <object id="6" name="cup" color="red" shape="cylinder" x="0.580" y="0.240" z="0.660" size="0.070"/>
  <object id="7" name="cup" color="red" shape="cylinder" x="0.300" y="-0.280" z="0.660" size="0.070"/>
  <object id="8" name="tomato" color="red" shape="sphere" x="0.460" y="0.120" z="0.658" size="0.065"/>
  <object id="9" name="tomato" color="red" shape="sphere" x="0.460" y="-0.100" z="0.672" size="0.095"/>
  <object id="10" name="papaya" color="yellow" shape="ellipsoid" x="0.620" y="-0.120" z="0.670" size="0.140"/>
  <object id="11" name="basket" color="brown" shape="box" x="0.420" y="0.470" z="0.650" size="0.280"/>
  <object id="12" name="basket" color="white" shape="box" x="0.420" y="-0.470" z="0.650" size="0.280"/>
  <object id="13" name="bowl" color="white" shape="cylinder" x="0.800" y="0.020" z="0.650" size="0.220"/>
</semantic_map>
