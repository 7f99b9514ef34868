<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 40: cocktail-bar counter, crowded (17 loose). Front row 5 olives green/black/green/green/black; row 2 jiggers big silver 6 / small silver 7 / small black 8, brown muddler 9; row 3 red cherries 10, 11, green mint 12, silver corkscrew 13, silver strainer 14; back row coasters white 15 / black 16, an orange 17. TWO SILVER ICE BUCKETS front left (18, holding a green bottle 24) and front right (19, empty); black tray back left (20) holding a green olive 22 and a red cherry 23; white bowl back right (21, empty). -->
<semantic_map frame="robot">
  <object id="1" name="olive" color="green" shape="sphere" x="0.285" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="olive" color="black" shape="sphere" x="0.285" y="0.125" z="0.6450" size="0.040"/>
  <object id="3" name="olive" color="green" shape="sphere" x="0.285" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="olive" color="green" shape="sphere" x="0.285" y="-0.125" z="0.6450" size="0.040"/>
  <object id="5" name="olive" color="black" shape="sphere" x="0.285" y="-0.250" z="0.6450" size="0.040"/>
  <object id="6" name="jigger" color="silver" shape="cylinder" x="0.440" y="0.230" z="0.6750" size="0.100"/>
  <object id="7" name="jigger" color="silver" shape="cylinder" x="0.440" y="0.090" z="0.6550" size="0.060"/>
  <object id="8" name="jigger" color="black" shape="cylinder" x="0.440" y="-0.050" z="0.6550" size="0.060"/>
  <object id="9" name="muddler" color="brown" shape="cylinder" x="0.440" y="-0.200" z="0.7250" size="0.200"/>
  <object id="10" name="cherry" color="red" shape="sphere" x="0.590" y="0.250" z="0.6450" size="0.040"/>
  <object id="11" name="cherry" color="red" shape="sphere" x="0.590" y="0.120" z="0.6450" size="0.040"/>
  <object id="12" name="mint" color="green" shape="box" x="0.590" y="-0.010" z="0.6650" size="0.080"/>
  <object id="13" name="corkscrew" color="silver" shape="box" x="0.590" y="-0.150" z="0.6850" size="0.120"/>
  <object id="14" name="strainer" color="silver" shape="cylinder" x="0.590" y="-0.310" z="0.7000" size="0.150"/>
  <object id="15" name="coaster" color="white" shape="cylinder" x="0.730" y="0.080" z="0.6750" size="0.100"/>
  <object id="16" name="coaster" color="black" shape="cylinder" x="0.730" y="-0.060" z="0.6750" size="0.100"/>
  <object id="17" name="orange" color="orange" shape="sphere" x="0.730" y="-0.200" z="0.6650" size="0.080"/>
  <object id="18" name="bucket" color="silver" shape="cylinder" x="0.340" y="0.540" z="0.6500" size="0.220"/>
  <object id="19" name="bucket" color="silver" shape="cylinder" x="0.330" y="-0.570" z="0.6500" size="0.220"/>
  <object id="20" name="tray" color="black" shape="box" x="0.770" y="0.420" z="0.6500" size="0.300"/>
  <object id="21" name="bowl" color="white" shape="cylinder" x="0.780" y="-0.420" z="0.6500" size="0.240"/>
  <object id="22" name="olive" color="green" shape="sphere" x="0.740" y="0.390" z="0.6450" size="0.040"/>
  <object id="23" name="cherry" color="red" shape="sphere" x="0.800" y="0.460" z="0.6450" size="0.040"/>
  <object id="24" name="bottle" color="green" shape="cylinder" x="0.350" y="0.550" z="0.7750" size="0.300"/>
</semantic_map>
