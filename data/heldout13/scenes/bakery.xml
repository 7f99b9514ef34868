<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="cupcake" color="pink" shape="cylinder" x="0.300" y="0.240" z="0.660" size="0.070"/>
  <object id="2" name="cupcake" color="white" shape="cylinder" x="0.300" y="0.120" z="0.660" size="0.070"/>
  <object id="3" name="cupcake" color="pink" shape="cylinder" x="0.300" y="0.000" z="0.660" size="0.070"/>
  <object id="4" name="cupcake" color="yellow" shape="cylinder" x="0.300" y="-0.120" z="0.660" size="0.070"/>
  <object id="5" name="cupcake" color="pink" shape="cylinder" x="0.300" y="-0.240" z="0.660" size="0.070"/>
  <object id="6" name="muffin" color="brown" shape="cylinder" x="0.440" y="0.200" z="0.670" size="0.090"/>
  <object id="7" name="muffin" color="brown" shape="cylinder" x="0.440" y="0.070" z="0.657" size="0.065"/>
  <object id="8" name="muffin" color="yellow" shape="cylinder" x="0.440" y="-0.060" z="0.657" size="0.065"/>
  <object id="9" name="bagel" color="brown" shape="torus" x="0.440" y="-0.200" z="0.675" size="0.100"/>
  <object id="10" name="pretzel" color="brown" shape="irregular" x="0.580" y="0.160" z="0.680" size="0.110"/>
  <object id="11" name="scone" color="yellow" shape="cylinder" x="0.580" y="0.020" z="0.665" size="0.080"/>
  <object id="12" name="cookie" color="brown" shape="cylinder" x="0.580" y="-0.120" z="0.660" size="0.070"/>
  <object id="13" name="box" color="white" shape="box" x="0.400" y="0.460" z="0.650" size="0.260"/>
  <object id="14" name="basket" color="brown" shape="box" x="0.400" y="-0.460" z="0.650" size="0.280"/>
  <object id="15" name="tray" color="white" shape="box" x="0.790" y="0.010" z="0.650" size="0.300"/>
  <object id="16" name="cookie" color="brown" shape="cylinder" x="0.780" y="0.050" z="0.660" size="0.070"/>
  <object id="17" name="bagel" color="brown" shape="torus" x="0.800" y="-0.060" z="0.675" size="0.100"/>
</semantic_map>
