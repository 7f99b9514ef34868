<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 21: hospital supply room, crowded (16 loose). Front row 5 ampoules; row 2 syringes big/small white, small blue, scalpel; row 3 two white swabs, yellow tourniquet, black stethoscope, grey splint; row 4 lancets blue/red. TWO WHITE BINS front left (17) and front right (18); blue tray back left (19) holding a white ampoule 20 and a white swab 21; yellow box back right (22). -->
<semantic_map frame="robot">
  <object id="1" name="ampoule" color="blue" shape="cylinder" x="0.280" y="0.260" z="0.6550" size="0.060"/>
  <object id="2" name="ampoule" color="white" shape="cylinder" x="0.280" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="ampoule" color="blue" shape="cylinder" x="0.280" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="ampoule" color="yellow" shape="cylinder" x="0.280" y="-0.130" z="0.6550" size="0.060"/>
  <object id="5" name="ampoule" color="white" shape="cylinder" x="0.280" y="-0.260" z="0.6550" size="0.060"/>
  <object id="6" name="syringe" color="white" shape="cylinder" x="0.430" y="0.230" z="0.7050" size="0.160"/>
  <object id="7" name="syringe" color="white" shape="cylinder" x="0.430" y="0.090" z="0.6750" size="0.100"/>
  <object id="8" name="syringe" color="blue" shape="cylinder" x="0.430" y="-0.050" z="0.6750" size="0.100"/>
  <object id="9" name="scalpel" color="silver" shape="box" x="0.430" y="-0.200" z="0.6950" size="0.140"/>
  <object id="10" name="swab" color="white" shape="cylinder" x="0.580" y="0.240" z="0.6650" size="0.080"/>
  <object id="11" name="swab" color="white" shape="cylinder" x="0.580" y="0.110" z="0.6650" size="0.080"/>
  <object id="12" name="tourniquet" color="yellow" shape="box" x="0.580" y="-0.020" z="0.7250" size="0.200"/>
  <object id="13" name="stethoscope" color="black" shape="box" x="0.580" y="-0.160" z="0.7500" size="0.250"/>
  <object id="14" name="splint" color="grey" shape="box" x="0.580" y="-0.310" z="0.7350" size="0.220"/>
  <object id="15" name="lancet" color="blue" shape="box" x="0.720" y="0.100" z="0.6500" size="0.050"/>
  <object id="16" name="lancet" color="red" shape="box" x="0.720" y="-0.050" z="0.6500" size="0.050"/>
  <object id="17" name="bin" color="white" shape="cylinder" x="0.350" y="0.560" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="white" shape="cylinder" x="0.350" y="-0.580" z="0.6500" size="0.260"/>
  <object id="19" name="tray" color="blue" shape="box" x="0.760" y="0.450" z="0.6500" size="0.300"/>
  <object id="20" name="ampoule" color="white" shape="cylinder" x="0.730" y="0.420" z="0.6550" size="0.060"/>
  <object id="21" name="swab" color="white" shape="cylinder" x="0.800" y="0.500" z="0.6650" size="0.080"/>
  <object id="22" name="box" color="yellow" shape="box" x="0.790" y="-0.450" z="0.6500" size="0.260"/>
</semantic_map>
