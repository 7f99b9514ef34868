<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="potato" color="brown" shape="sphere" x="0.280" y="0.280" z="0.6800" size="0.110"/>
  <object id="2" name="potato" color="brown" shape="sphere" x="0.280" y="0.140" z="0.6600" size="0.070"/>
  <object id="3" name="potato" color="brown" shape="sphere" x="0.280" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="garlic" color="white" shape="sphere" x="0.280" y="-0.140" z="0.6500" size="0.050"/>
  <object id="5" name="garlic" color="white" shape="sphere" x="0.280" y="-0.280" z="0.6500" size="0.050"/>
  <object id="6" name="cucumber" color="green" shape="cylinder" x="0.420" y="0.300" z="0.7250" size="0.200"/>
  <object id="7" name="cucumber" color="green" shape="cylinder" x="0.420" y="0.120" z="0.7250" size="0.200"/>
  <object id="8" name="apricot" color="orange" shape="sphere" x="0.420" y="-0.050" z="0.6500" size="0.050"/>
  <object id="9" name="apricot" color="orange" shape="sphere" x="0.420" y="-0.150" z="0.6500" size="0.050"/>
  <object id="10" name="apricot" color="orange" shape="sphere" x="0.420" y="-0.250" z="0.6500" size="0.050"/>
  <object id="11" name="mango" color="yellow" shape="ellipsoid" x="0.560" y="0.280" z="0.6800" size="0.110"/>
  <object id="12" name="mango" color="green" shape="ellipsoid" x="0.560" y="0.140" z="0.6800" size="0.110"/>
  <object id="13" name="pear" color="yellow" shape="sphere" x="0.560" y="0.000" z="0.6700" size="0.090"/>
  <object id="14" name="pear" color="green" shape="sphere" x="0.560" y="-0.140" z="0.6700" size="0.090"/>
  <object id="15" name="orange" color="orange" shape="sphere" x="0.560" y="-0.280" z="0.6650" size="0.080"/>
  <object id="16" name="grapefruit" color="pink" shape="sphere" x="0.700" y="0.200" z="0.6900" size="0.130"/>
  <object id="17" name="grapefruit" color="yellow" shape="sphere" x="0.700" y="0.000" z="0.6900" size="0.130"/>
  <object id="18" name="coconut" color="brown" shape="sphere" x="0.700" y="-0.200" z="0.6950" size="0.140"/>
  <object id="19" name="basket" color="brown" shape="box" x="0.350" y="0.620" z="0.6500" size="0.280"/>
  <object id="20" name="bin" color="green" shape="cylinder" x="0.350" y="-0.620" z="0.6500" size="0.280"/>
  <object id="21" name="bucket" color="orange" shape="cylinder" x="0.860" y="0.000" z="0.6500" size="0.240"/>
</semantic_map>
