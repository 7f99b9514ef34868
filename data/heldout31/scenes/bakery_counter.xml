<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 31: bakery counter. Front row 4 buns white/brown/white/white + an orange (fruit); row 2 brioches big yellow 6 / small yellow 7 / small brown 8, yellow lemon 9; row 3 pies orange 10 / red 11, brown churros 12, 13. TWO BROWN BASKETS at the back, left (14, holding a white bun 18 and a small yellow brioche 19) and right (15, empty); silver tray front left (16); white box front right (17). -->
<semantic_map frame="robot">
  <object id="1" name="bun" color="white" shape="sphere" x="0.300" y="0.210" z="0.6650" size="0.080"/>
  <object id="2" name="bun" color="brown" shape="sphere" x="0.300" y="0.070" z="0.6650" size="0.080"/>
  <object id="3" name="bun" color="white" shape="sphere" x="0.300" y="-0.070" z="0.6650" size="0.080"/>
  <object id="4" name="bun" color="white" shape="sphere" x="0.300" y="-0.210" z="0.6650" size="0.080"/>
  <object id="5" name="orange" color="orange" shape="sphere" x="0.300" y="-0.350" z="0.6650" size="0.080"/>
  <object id="6" name="brioche" color="yellow" shape="sphere" x="0.450" y="0.240" z="0.6950" size="0.140"/>
  <object id="7" name="brioche" color="yellow" shape="sphere" x="0.450" y="0.090" z="0.6700" size="0.090"/>
  <object id="8" name="brioche" color="brown" shape="sphere" x="0.450" y="-0.060" z="0.6700" size="0.090"/>
  <object id="9" name="lemon" color="yellow" shape="sphere" x="0.450" y="-0.200" z="0.6650" size="0.080"/>
  <object id="10" name="pie" color="orange" shape="cylinder" x="0.600" y="0.200" z="0.7250" size="0.200"/>
  <object id="11" name="pie" color="red" shape="cylinder" x="0.600" y="0.000" z="0.7250" size="0.200"/>
  <object id="12" name="churro" color="brown" shape="cylinder" x="0.600" y="-0.170" z="0.7000" size="0.150"/>
  <object id="13" name="churro" color="brown" shape="cylinder" x="0.600" y="-0.300" z="0.7000" size="0.150"/>
  <object id="14" name="basket" color="brown" shape="box" x="0.770" y="0.400" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.770" y="-0.420" z="0.6500" size="0.260"/>
  <object id="16" name="tray" color="silver" shape="box" x="0.330" y="0.520" z="0.6500" size="0.280"/>
  <object id="17" name="box" color="white" shape="box" x="0.340" y="-0.540" z="0.6500" size="0.240"/>
  <object id="18" name="bun" color="white" shape="sphere" x="0.750" y="0.380" z="0.6650" size="0.080"/>
  <object id="19" name="brioche" color="yellow" shape="sphere" x="0.800" y="0.420" z="0.6700" size="0.090"/>
</semantic_map>
