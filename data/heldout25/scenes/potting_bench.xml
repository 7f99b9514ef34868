<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 25: garden potting bench. Front row 4 pebbles grey/white/grey/grey + brown dibber; row 2 cacti big 6 / small 7 (green), succulents green 8 / purple 9, brown twine; row 3 green fern, red shears, red rake. Red bucket front left (14); TWO BLACK TRAYS on the right at the same y, front (15) and back (16); brown basket back left (17) holding a purple succulent 18 and a grey pebble 19. -->
<semantic_map frame="robot">
  <object id="1" name="pebble" color="grey" shape="sphere" x="0.310" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="pebble" color="white" shape="sphere" x="0.310" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="pebble" color="grey" shape="sphere" x="0.310" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="pebble" color="grey" shape="sphere" x="0.310" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="dibber" color="brown" shape="cylinder" x="0.310" y="-0.260" z="0.7000" size="0.150"/>
  <object id="6" name="cactus" color="green" shape="cylinder" x="0.460" y="0.260" z="0.6950" size="0.140"/>
  <object id="7" name="cactus" color="green" shape="cylinder" x="0.460" y="0.110" z="0.6700" size="0.090"/>
  <object id="8" name="succulent" color="green" shape="cylinder" x="0.460" y="-0.030" z="0.6650" size="0.080"/>
  <object id="9" name="succulent" color="purple" shape="cylinder" x="0.460" y="-0.170" z="0.6650" size="0.080"/>
  <object id="10" name="twine" color="brown" shape="cylinder" x="0.460" y="-0.310" z="0.6600" size="0.070"/>
  <object id="11" name="fern" color="green" shape="cylinder" x="0.620" y="0.200" z="0.7250" size="0.200"/>
  <object id="12" name="shears" color="red" shape="box" x="0.620" y="0.000" z="0.7150" size="0.180"/>
  <object id="13" name="rake" color="red" shape="box" x="0.620" y="-0.220" z="0.7350" size="0.220"/>
  <object id="14" name="bucket" color="red" shape="cylinder" x="0.340" y="0.520" z="0.6500" size="0.240"/>
  <object id="15" name="tray" color="black" shape="box" x="0.350" y="-0.520" z="0.6500" size="0.280"/>
  <object id="16" name="tray" color="black" shape="box" x="0.770" y="-0.520" z="0.6500" size="0.280"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.770" y="0.420" z="0.6500" size="0.260"/>
  <object id="18" name="succulent" color="purple" shape="cylinder" x="0.750" y="0.400" z="0.6650" size="0.080"/>
  <object id="19" name="pebble" color="grey" shape="sphere" x="0.800" y="0.450" z="0.6450" size="0.040"/>
</semantic_map>
