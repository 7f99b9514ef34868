<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 34: picnic table. Front row 4 tumblers red/orange/red/red (even row; middle red = 3); row 2 watermelons big green 5 / small green 6, an orange (fruit) 7, yellow cracker 8; row 3 green pickles 9, 10, brown drumstick 11, silver skewer 12. TWO BROWN BASKETS on the right at the same y, front (13) and back (14, holding an orange 17); blue bowl back left (15) holding a pickle 18; white tray front left (16) holding a red tumbler 19. -->
<semantic_map frame="robot">
  <object id="1" name="tumbler" color="red" shape="cylinder" x="0.300" y="0.210" z="0.6700" size="0.090"/>
  <object id="2" name="tumbler" color="orange" shape="cylinder" x="0.300" y="0.070" z="0.6700" size="0.090"/>
  <object id="3" name="tumbler" color="red" shape="cylinder" x="0.300" y="-0.070" z="0.6700" size="0.090"/>
  <object id="4" name="tumbler" color="red" shape="cylinder" x="0.300" y="-0.210" z="0.6700" size="0.090"/>
  <object id="5" name="watermelon" color="green" shape="sphere" x="0.460" y="0.230" z="0.7250" size="0.200"/>
  <object id="6" name="watermelon" color="green" shape="sphere" x="0.460" y="0.020" z="0.6900" size="0.130"/>
  <object id="7" name="orange" color="orange" shape="sphere" x="0.460" y="-0.150" z="0.6650" size="0.080"/>
  <object id="8" name="cracker" color="yellow" shape="box" x="0.460" y="-0.280" z="0.6550" size="0.060"/>
  <object id="9" name="pickle" color="green" shape="cylinder" x="0.620" y="0.200" z="0.6600" size="0.070"/>
  <object id="10" name="pickle" color="green" shape="cylinder" x="0.620" y="0.070" z="0.6600" size="0.070"/>
  <object id="11" name="drumstick" color="brown" shape="irregular" x="0.620" y="-0.070" z="0.6850" size="0.120"/>
  <object id="12" name="skewer" color="silver" shape="cylinder" x="0.620" y="-0.220" z="0.7150" size="0.180"/>
  <object id="13" name="basket" color="brown" shape="box" x="0.340" y="-0.470" z="0.6500" size="0.280"/>
  <object id="14" name="basket" color="brown" shape="box" x="0.780" y="-0.470" z="0.6500" size="0.280"/>
  <object id="15" name="bowl" color="blue" shape="cylinder" x="0.780" y="0.420" z="0.6500" size="0.200"/>
  <object id="16" name="tray" color="white" shape="box" x="0.340" y="0.500" z="0.6500" size="0.260"/>
  <object id="17" name="orange" color="orange" shape="sphere" x="0.760" y="-0.450" z="0.6650" size="0.080"/>
  <object id="18" name="pickle" color="green" shape="cylinder" x="0.770" y="0.400" z="0.6600" size="0.070"/>
  <object id="19" name="tumbler" color="red" shape="cylinder" x="0.350" y="0.490" z="0.6700" size="0.090"/>
</semantic_map>
