<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="radish" color="red" shape="sphere" x="0.280" y="0.210" z="0.647" size="0.045"/>
  <object id="2" name="radish" color="red" shape="sphere" x="0.280" y="0.130" z="0.647" size="0.045"/>
  <object id="3" name="radish" color="white" shape="sphere" x="0.280" y="0.050" z="0.647" size="0.045"/>
  <object id="4" name="radish" color="red" shape="sphere" x="0.280" y="-0.030" z="0.647" size="0.045"/>
  <object id="5" name="beet" color="purple" shape="sphere" x="0.280" y="-0.130" z="0.665" size="0.080"/>
  <object id="6" name="mushroom" color="brown" shape="sphere" x="0.420" y="0.240" z="0.665" size="0.080"/>
  <object id="7" name="mushroom" color="brown" shape="sphere" x="0.420" y="0.150" z="0.650" size="0.050"/>
  <object id="8" name="mushroom" color="white" shape="sphere" x="0.420" y="0.070" z="0.650" size="0.050"/>
  <object id="9" name="zucchini" color="green" shape="cylinder" x="0.420" y="-0.030" z="0.725" size="0.200"/>
  <object id="10" name="zucchini" color="yellow" shape="cylinder" x="0.420" y="-0.150" z="0.725" size="0.200"/>
  <object id="11" name="cabbage" color="green" shape="sphere" x="0.560" y="0.200" z="0.715" size="0.180"/>
  <object id="12" name="cabbage" color="purple" shape="sphere" x="0.560" y="0.020" z="0.690" size="0.130"/>
  <object id="13" name="turnip" color="white" shape="sphere" x="0.560" y="-0.140" z="0.660" size="0.070"/>
  <object id="14" name="leek" color="green" shape="cylinder" x="0.700" y="0.150" z="0.775" size="0.300"/>
  <object id="15" name="beet" color="purple" shape="sphere" x="0.700" y="0.000" z="0.665" size="0.080"/>
  <object id="16" name="radish" color="red" shape="sphere" x="0.700" y="-0.100" z="0.647" size="0.045"/>
  <object id="17" name="basket" color="green" shape="box" x="0.400" y="-0.380" z="0.650" size="0.260"/>
  <object id="18" name="box" color="brown" shape="box" x="0.450" y="0.420" z="0.650" size="0.240"/>
  <object id="19" name="bucket" color="green" shape="cylinder" x="0.750" y="-0.330" z="0.650" size="0.240"/>
  <object id="20" name="mushroom" color="white" shape="sphere" x="0.760" y="-0.340" z="0.650" size="0.050"/>
</semantic_map>
