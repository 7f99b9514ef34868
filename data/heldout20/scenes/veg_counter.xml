<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="carrot" color="orange" shape="cylinder" x="0.300" y="0.240" z="0.705" size="0.160"/>
  <object id="2" name="carrot" color="orange" shape="cylinder" x="0.300" y="0.130" z="0.705" size="0.160"/>
  <object id="3" name="carrot" color="orange" shape="cylinder" x="0.300" y="0.020" z="0.705" size="0.160"/>
  <object id="4" name="radish" color="red" shape="sphere" x="0.300" y="-0.090" z="0.647" size="0.045"/>
  <object id="5" name="radish" color="red" shape="sphere" x="0.300" y="-0.190" z="0.647" size="0.045"/>
  <object id="6" name="pepper" color="red" shape="sphere" x="0.430" y="0.250" z="0.670" size="0.090"/>
  <object id="7" name="pepper" color="green" shape="sphere" x="0.430" y="0.140" z="0.670" size="0.090"/>
  <object id="8" name="pepper" color="yellow" shape="sphere" x="0.430" y="0.030" z="0.670" size="0.090"/>
  <object id="9" name="pepper" color="green" shape="sphere" x="0.430" y="-0.080" z="0.670" size="0.090"/>
  <object id="10" name="shallot" color="purple" shape="sphere" x="0.430" y="-0.190" z="0.650" size="0.050"/>
  <object id="11" name="parsnip" color="white" shape="cylinder" x="0.560" y="0.230" z="0.735" size="0.220"/>
  <object id="12" name="parsnip" color="white" shape="cylinder" x="0.560" y="0.110" z="0.700" size="0.150"/>
  <object id="13" name="eggplant" color="purple" shape="cylinder" x="0.560" y="-0.010" z="0.725" size="0.200"/>
  <object id="14" name="mushroom" color="white" shape="sphere" x="0.560" y="-0.130" z="0.650" size="0.050"/>
  <object id="15" name="shallot" color="purple" shape="sphere" x="0.560" y="-0.230" z="0.650" size="0.050"/>
  <object id="16" name="celery" color="green" shape="cylinder" x="0.690" y="0.200" z="0.775" size="0.300"/>
  <object id="17" name="corn" color="yellow" shape="cylinder" x="0.690" y="0.060" z="0.725" size="0.200"/>
  <object id="18" name="basket" color="orange" shape="box" x="0.380" y="0.490" z="0.650" size="0.260"/>
  <object id="19" name="bin" color="green" shape="cylinder" x="0.400" y="-0.460" z="0.650" size="0.260"/>
  <object id="20" name="bowl" color="white" shape="cylinder" x="0.800" y="-0.200" z="0.650" size="0.220"/>
  <object id="21" name="mushroom" color="white" shape="sphere" x="0.800" y="-0.190" z="0.650" size="0.050"/>
  <object id="22" name="carrot" color="orange" shape="cylinder" x="0.370" y="0.500" z="0.705" size="0.160"/>
</semantic_map>
