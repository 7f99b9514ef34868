<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 32: toy-repair workshop. Front row 4 wheels black/red/black/black (even: no middle wheel; middle black wheel = 3); row 2 robots big blue 5 / small blue 6 / small red 7, red kite 8; row 3 bunnies brown 9 / white 10, yellow xylophone 11, green pinwheel 12. TWO YELLOW BASKETS front left (13, holding a white bunny 17) and front right (14, empty); yellow box at the back (15, empty); grey bin back left (16) holding a small red robot 18 and a black wheel 19. -->
<semantic_map frame="robot">
  <object id="1" name="wheel" color="black" shape="cylinder" x="0.300" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="wheel" color="red" shape="cylinder" x="0.300" y="0.090" z="0.6650" size="0.080"/>
  <object id="3" name="wheel" color="black" shape="cylinder" x="0.300" y="-0.060" z="0.6650" size="0.080"/>
  <object id="4" name="wheel" color="black" shape="cylinder" x="0.300" y="-0.210" z="0.6650" size="0.080"/>
  <object id="5" name="robot" color="blue" shape="box" x="0.450" y="0.260" z="0.7150" size="0.180"/>
  <object id="6" name="robot" color="blue" shape="box" x="0.450" y="0.080" z="0.6800" size="0.110"/>
  <object id="7" name="robot" color="red" shape="box" x="0.450" y="-0.070" z="0.6800" size="0.110"/>
  <object id="8" name="kite" color="red" shape="box" x="0.450" y="-0.250" z="0.7250" size="0.200"/>
  <object id="9" name="bunny" color="brown" shape="box" x="0.610" y="0.250" z="0.6950" size="0.140"/>
  <object id="10" name="bunny" color="white" shape="box" x="0.610" y="0.100" z="0.6950" size="0.140"/>
  <object id="11" name="xylophone" color="yellow" shape="box" x="0.610" y="-0.080" z="0.7450" size="0.240"/>
  <object id="12" name="pinwheel" color="green" shape="cylinder" x="0.610" y="-0.260" z="0.6900" size="0.130"/>
  <object id="13" name="basket" color="yellow" shape="box" x="0.380" y="0.530" z="0.6500" size="0.280"/>
  <object id="14" name="basket" color="yellow" shape="box" x="0.380" y="-0.530" z="0.6500" size="0.280"/>
  <object id="15" name="box" color="yellow" shape="box" x="0.790" y="0.000" z="0.6500" size="0.260"/>
  <object id="16" name="bin" color="grey" shape="cylinder" x="0.760" y="0.430" z="0.6500" size="0.260"/>
  <object id="17" name="bunny" color="white" shape="box" x="0.370" y="0.540" z="0.6950" size="0.140"/>
  <object id="18" name="robot" color="red" shape="box" x="0.740" y="0.410" z="0.6800" size="0.110"/>
  <object id="19" name="wheel" color="black" shape="cylinder" x="0.790" y="0.460" z="0.6650" size="0.080"/>
</semantic_map>
