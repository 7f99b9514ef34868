<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 25: pharmacy counter, crowded (17 loose). Front row 5 capsules red/red/white/blue/red; row 2 pillboxes big green 6 / small green 7 / small white 8, pacifiers pink 9 / blue 10; row 3 orange earplugs 11, 12, yellow sunscreen, green mouthwash, white balm; back row teethers yellow 16 / red 17. TWO WHITE BASKETS front left (18) and front right (19); blue tray back left (20) holding a white capsule 22 and a pink pacifier 23; grey bin back right (21). -->
<semantic_map frame="robot">
  <object id="1" name="capsule" color="red" shape="cylinder" x="0.290" y="0.260" z="0.6400" size="0.030"/>
  <object id="2" name="capsule" color="red" shape="cylinder" x="0.290" y="0.130" z="0.6400" size="0.030"/>
  <object id="3" name="capsule" color="white" shape="cylinder" x="0.290" y="0.000" z="0.6400" size="0.030"/>
  <object id="4" name="capsule" color="blue" shape="cylinder" x="0.290" y="-0.130" z="0.6400" size="0.030"/>
  <object id="5" name="capsule" color="red" shape="cylinder" x="0.290" y="-0.260" z="0.6400" size="0.030"/>
  <object id="6" name="pillbox" color="green" shape="box" x="0.440" y="0.250" z="0.6850" size="0.120"/>
  <object id="7" name="pillbox" color="green" shape="box" x="0.440" y="0.110" z="0.6650" size="0.080"/>
  <object id="8" name="pillbox" color="white" shape="box" x="0.440" y="-0.030" z="0.6650" size="0.080"/>
  <object id="9" name="pacifier" color="pink" shape="cylinder" x="0.440" y="-0.170" z="0.6600" size="0.070"/>
  <object id="10" name="pacifier" color="blue" shape="cylinder" x="0.440" y="-0.300" z="0.6600" size="0.070"/>
  <object id="11" name="earplug" color="orange" shape="cylinder" x="0.590" y="0.230" z="0.6400" size="0.030"/>
  <object id="12" name="earplug" color="orange" shape="cylinder" x="0.590" y="0.120" z="0.6400" size="0.030"/>
  <object id="13" name="sunscreen" color="yellow" shape="cylinder" x="0.590" y="0.000" z="0.7000" size="0.150"/>
  <object id="14" name="mouthwash" color="green" shape="cylinder" x="0.590" y="-0.170" z="0.7150" size="0.180"/>
  <object id="15" name="balm" color="white" shape="cylinder" x="0.590" y="-0.300" z="0.6500" size="0.050"/>
  <object id="16" name="teether" color="yellow" shape="box" x="0.730" y="0.080" z="0.6650" size="0.080"/>
  <object id="17" name="teether" color="red" shape="box" x="0.730" y="-0.070" z="0.6650" size="0.080"/>
  <object id="18" name="basket" color="white" shape="box" x="0.350" y="0.520" z="0.6500" size="0.260"/>
  <object id="19" name="basket" color="white" shape="box" x="0.350" y="-0.540" z="0.6500" size="0.260"/>
  <object id="20" name="tray" color="blue" shape="box" x="0.760" y="0.420" z="0.6500" size="0.280"/>
  <object id="21" name="bin" color="grey" shape="cylinder" x="0.780" y="-0.420" z="0.6500" size="0.240"/>
  <object id="22" name="capsule" color="white" shape="cylinder" x="0.740" y="0.400" z="0.6400" size="0.030"/>
  <object id="23" name="pacifier" color="pink" shape="cylinder" x="0.790" y="0.460" z="0.6600" size="0.070"/>
</semantic_map>
