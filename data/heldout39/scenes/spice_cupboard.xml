<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 39: home kitchen spice and tea shelf. Front row teacups white 1 / blue 2 / white 3 / white 4 + green cruet 5; row 2 caddies big black 6 / small black 7 / small green 8 + grey mortar 9; row 3 red paprika 10, yellow turmeric 11, brown cumin 12, silver infuser 13; white saucer 14 behind the turmeric. TWO BROWN BASKETS front left (15) and front right (16, holding a small green caddy 20); black tray back left (17, holding a white teacup 19); red box back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="teacup" color="white" shape="cylinder" x="0.290" y="0.250" z="0.6650" size="0.080"/>
  <object id="2" name="teacup" color="blue" shape="cylinder" x="0.290" y="0.110" z="0.6650" size="0.080"/>
  <object id="3" name="teacup" color="white" shape="cylinder" x="0.290" y="-0.030" z="0.6650" size="0.080"/>
  <object id="4" name="teacup" color="white" shape="cylinder" x="0.290" y="-0.170" z="0.6650" size="0.080"/>
  <object id="5" name="cruet" color="green" shape="cylinder" x="0.290" y="-0.320" z="0.6850" size="0.120"/>
  <object id="6" name="caddy" color="black" shape="cylinder" x="0.450" y="0.240" z="0.7000" size="0.150"/>
  <object id="7" name="caddy" color="black" shape="cylinder" x="0.450" y="0.075" z="0.6700" size="0.090"/>
  <object id="8" name="caddy" color="green" shape="cylinder" x="0.450" y="-0.075" z="0.6700" size="0.090"/>
  <object id="9" name="mortar" color="grey" shape="cylinder" x="0.450" y="-0.240" z="0.6900" size="0.130"/>
  <object id="10" name="paprika" color="red" shape="cylinder" x="0.610" y="0.215" z="0.6600" size="0.070"/>
  <object id="11" name="turmeric" color="yellow" shape="cylinder" x="0.610" y="0.075" z="0.6600" size="0.070"/>
  <object id="12" name="cumin" color="brown" shape="cylinder" x="0.610" y="-0.075" z="0.6600" size="0.070"/>
  <object id="13" name="infuser" color="silver" shape="sphere" x="0.610" y="-0.235" z="0.6550" size="0.060"/>
  <object id="14" name="saucer" color="white" shape="cylinder" x="0.705" y="0.075" z="0.6750" size="0.100"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.350" y="0.505" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.350" y="-0.525" z="0.6500" size="0.260"/>
  <object id="17" name="tray" color="black" shape="box" x="0.785" y="0.320" z="0.6500" size="0.280"/>
  <object id="18" name="box" color="red" shape="box" x="0.780" y="-0.330" z="0.6500" size="0.240"/>
  <object id="19" name="teacup" color="white" shape="cylinder" x="0.770" y="0.300" z="0.6650" size="0.080"/>
  <object id="20" name="caddy" color="green" shape="cylinder" x="0.360" y="-0.500" z="0.6700" size="0.090"/>
</semantic_map>
