<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="marker" color="red" shape="cylinder" x="0.320" y="0.180" z="0.690" size="0.130"/>
  <object id="2" name="marker" color="blue" shape="cylinder" x="0.320" y="0.080" z="0.690" size="0.130"/>
  <object id="3" name="marker" color="red" shape="cylinder" x="0.320" y="-0.020" z="0.690" size="0.130"/>
  <object id="4" name="marker" color="green" shape="cylinder" x="0.320" y="-0.120" z="0.690" size="0.130"/>
  <object id="5" name="battery" color="silver" shape="cylinder" x="0.470" y="0.200" z="0.655" size="0.060"/>
  <object id="6" name="battery" color="silver" shape="cylinder" x="0.470" y="0.120" z="0.647" size="0.045"/>
  <object id="7" name="battery" color="silver" shape="cylinder" x="0.470" y="0.040" z="0.647" size="0.045"/>
  <object id="8" name="calculator" color="black" shape="box" x="0.470" y="-0.080" z="0.700" size="0.150"/>
  <object id="9" name="keys" color="silver" shape="box" x="0.620" y="0.150" z="0.665" size="0.080"/>
  <object id="10" name="phone" color="black" shape="box" x="0.620" y="0.000" z="0.695" size="0.140"/>
  <object id="11" name="glue" color="white" shape="cylinder" x="0.620" y="-0.140" z="0.670" size="0.090"/>
  <object id="12" name="tray" color="blue" shape="box" x="0.360" y="-0.340" z="0.650" size="0.260"/>
  <object id="13" name="box" color="blue" shape="box" x="0.700" y="0.380" z="0.650" size="0.240"/>
  <object id="14" name="bin" color="black" shape="cylinder" x="0.720" y="-0.320" z="0.650" size="0.240"/>
  <object id="15" name="marker" color="blue" shape="cylinder" x="0.720" y="-0.310" z="0.690" size="0.130"/>
</semantic_map>
