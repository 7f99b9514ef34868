<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 12: Pet-care shelf: front row collars red/black/red/purple + black leash; row 2 white bones big/small, brown bone small, blue brush; row 3 grey toy mouse, yellow scoop, orange frisbee. PURPLE basket (left) and PURPLE box (right); grey bin at the back holds a red collar (16) and a grey mouse (17). -->
<semantic_map frame="robot">
  <object id="1" name="collar" color="red" shape="torus" x="0.300" y="0.240" z="0.6850" size="0.120"/>
  <object id="2" name="collar" color="black" shape="torus" x="0.300" y="0.120" z="0.6850" size="0.120"/>
  <object id="3" name="collar" color="red" shape="torus" x="0.300" y="0.000" z="0.6850" size="0.120"/>
  <object id="4" name="collar" color="purple" shape="torus" x="0.300" y="-0.120" z="0.6850" size="0.120"/>
  <object id="5" name="leash" color="black" shape="box" x="0.300" y="-0.250" z="0.7500" size="0.250"/>
  <object id="6" name="bone" color="white" shape="box" x="0.460" y="0.210" z="0.7050" size="0.160"/>
  <object id="7" name="bone" color="white" shape="box" x="0.460" y="0.060" z="0.6750" size="0.100"/>
  <object id="8" name="bone" color="brown" shape="box" x="0.460" y="-0.090" z="0.6750" size="0.100"/>
  <object id="9" name="brush" color="blue" shape="box" x="0.460" y="-0.240" z="0.7000" size="0.150"/>
  <object id="10" name="mouse" color="grey" shape="sphere" x="0.620" y="0.160" z="0.6600" size="0.070"/>
  <object id="11" name="scoop" color="yellow" shape="box" x="0.620" y="0.000" z="0.7000" size="0.150"/>
  <object id="12" name="frisbee" color="orange" shape="cylinder" x="0.620" y="-0.170" z="0.7400" size="0.230"/>
  <object id="13" name="basket" color="purple" shape="box" x="0.380" y="0.580" z="0.6500" size="0.280"/>
  <object id="14" name="box" color="purple" shape="box" x="0.360" y="-0.580" z="0.6500" size="0.260"/>
  <object id="15" name="bin" color="grey" shape="box" x="0.820" y="0.100" z="0.6500" size="0.260"/>
  <object id="16" name="collar" color="red" shape="torus" x="0.810" y="0.120" z="0.6850" size="0.120"/>
  <object id="17" name="mouse" color="grey" shape="sphere" x="0.840" y="0.060" z="0.6600" size="0.070"/>
</semantic_map>
