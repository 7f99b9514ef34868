<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 16: Tea and spice shelf: front row of 4 tea tins (green, black, green, red; one size); row 2 shakers big red 5 / small red 6 / small white 7 + cinnamon; row 3 teapot, grinder, ginger; teabags orange/yellow on the right. Green box (left, a small white shaker 18 inside), green basket (right), brown tray (back, a green tin 17 inside). -->
<semantic_map frame="robot">
  <object id="1" name="tin" color="green" shape="cylinder" x="0.300" y="0.210" z="0.6650" size="0.080"/>
  <object id="2" name="tin" color="black" shape="cylinder" x="0.300" y="0.090" z="0.6650" size="0.080"/>
  <object id="3" name="tin" color="green" shape="cylinder" x="0.300" y="-0.030" z="0.6650" size="0.080"/>
  <object id="4" name="tin" color="red" shape="cylinder" x="0.300" y="-0.150" z="0.6650" size="0.080"/>
  <object id="5" name="shaker" color="red" shape="cylinder" x="0.440" y="0.220" z="0.6800" size="0.110"/>
  <object id="6" name="shaker" color="red" shape="cylinder" x="0.440" y="0.100" z="0.6600" size="0.070"/>
  <object id="7" name="shaker" color="white" shape="cylinder" x="0.440" y="-0.020" z="0.6600" size="0.070"/>
  <object id="8" name="cinnamon" color="brown" shape="cylinder" x="0.440" y="-0.160" z="0.6850" size="0.120"/>
  <object id="9" name="teapot" color="white" shape="sphere" x="0.600" y="0.170" z="0.7050" size="0.160"/>
  <object id="10" name="grinder" color="black" shape="cylinder" x="0.600" y="0.010" z="0.6950" size="0.140"/>
  <object id="11" name="ginger" color="yellow" shape="cylinder" x="0.600" y="-0.150" z="0.6700" size="0.090"/>
  <object id="12" name="teabag" color="orange" shape="box" x="0.360" y="-0.300" z="0.6550" size="0.060"/>
  <object id="13" name="teabag" color="yellow" shape="box" x="0.520" y="-0.300" z="0.6550" size="0.060"/>
  <object id="14" name="box" color="green" shape="box" x="0.420" y="0.460" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="green" shape="box" x="0.430" y="-0.490" z="0.6500" size="0.280"/>
  <object id="16" name="tray" color="brown" shape="box" x="0.775" y="0.020" z="0.6500" size="0.280"/>
  <object id="17" name="tin" color="green" shape="cylinder" x="0.780" y="0.050" z="0.6650" size="0.080"/>
  <object id="18" name="shaker" color="white" shape="cylinder" x="0.430" y="0.470" z="0.6600" size="0.070"/>
</semantic_map>
