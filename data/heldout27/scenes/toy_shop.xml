<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 27: toy-shop shelf. Front row 5 marbles blue/blue/green/red/blue; row 2 dinosaurs big green 6 / small green 7 / small orange 8, blue spinner; row 3 brown puppet, red puppet, red train, yellow rattle. TWO BLUE BASKETS front left (14) and front right (15); red box back centre (16) holding a small green dinosaur 18; yellow bucket back right (17) holding a blue marble 19 and a green marble 20. -->
<semantic_map frame="robot">
  <object id="1" name="marble" color="blue" shape="sphere" x="0.300" y="0.260" z="0.6400" size="0.030"/>
  <object id="2" name="marble" color="blue" shape="sphere" x="0.300" y="0.130" z="0.6400" size="0.030"/>
  <object id="3" name="marble" color="green" shape="sphere" x="0.300" y="0.000" z="0.6400" size="0.030"/>
  <object id="4" name="marble" color="red" shape="sphere" x="0.300" y="-0.130" z="0.6400" size="0.030"/>
  <object id="5" name="marble" color="blue" shape="sphere" x="0.300" y="-0.260" z="0.6400" size="0.030"/>
  <object id="6" name="dinosaur" color="green" shape="box" x="0.450" y="0.250" z="0.7250" size="0.200"/>
  <object id="7" name="dinosaur" color="green" shape="box" x="0.450" y="0.090" z="0.6850" size="0.120"/>
  <object id="8" name="dinosaur" color="orange" shape="box" x="0.450" y="-0.060" z="0.6850" size="0.120"/>
  <object id="9" name="spinner" color="blue" shape="cylinder" x="0.450" y="-0.210" z="0.6600" size="0.070"/>
  <object id="10" name="puppet" color="brown" shape="box" x="0.610" y="0.230" z="0.7150" size="0.180"/>
  <object id="11" name="puppet" color="red" shape="box" x="0.610" y="0.070" z="0.7150" size="0.180"/>
  <object id="12" name="train" color="red" shape="box" x="0.610" y="-0.090" z="0.7250" size="0.200"/>
  <object id="13" name="rattle" color="yellow" shape="cylinder" x="0.610" y="-0.240" z="0.6800" size="0.110"/>
  <object id="14" name="basket" color="blue" shape="box" x="0.340" y="0.530" z="0.6500" size="0.280"/>
  <object id="15" name="basket" color="blue" shape="box" x="0.340" y="-0.530" z="0.6500" size="0.280"/>
  <object id="16" name="box" color="red" shape="box" x="0.830" y="0.020" z="0.6500" size="0.240"/>
  <object id="17" name="bucket" color="yellow" shape="cylinder" x="0.790" y="-0.440" z="0.6500" size="0.220"/>
  <object id="18" name="dinosaur" color="green" shape="box" x="0.840" y="0.000" z="0.6850" size="0.120"/>
  <object id="19" name="marble" color="blue" shape="sphere" x="0.780" y="-0.420" z="0.6400" size="0.030"/>
  <object id="20" name="marble" color="green" shape="sphere" x="0.810" y="-0.460" z="0.6400" size="0.030"/>
</semantic_map>
