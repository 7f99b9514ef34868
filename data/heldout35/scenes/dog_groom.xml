<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 35: dog-grooming table. Front row 4 treats brown/white/brown/brown (even, one size); row 2 slickers big blue 5 / small blue 6 / small pink 7, silver clipper; back row squeakers yellow/pink (round), red bandana, black muzzle. TWO BROWN BASKETS diagonal: front left (13) and back right (14, holding a yellow squeaker 19); white bowl front right (15) holding a brown treat 17 and a white treat 18; blue bucket back left (16). -->
<semantic_map frame="robot">
  <object id="1" name="treat" color="brown" shape="box" x="0.300" y="0.210" z="0.6500" size="0.050"/>
  <object id="2" name="treat" color="white" shape="box" x="0.300" y="0.070" z="0.6500" size="0.050"/>
  <object id="3" name="treat" color="brown" shape="box" x="0.300" y="-0.070" z="0.6500" size="0.050"/>
  <object id="4" name="treat" color="brown" shape="box" x="0.300" y="-0.210" z="0.6500" size="0.050"/>
  <object id="5" name="slicker" color="blue" shape="box" x="0.450" y="0.250" z="0.7000" size="0.150"/>
  <object id="6" name="slicker" color="blue" shape="box" x="0.450" y="0.090" z="0.6750" size="0.100"/>
  <object id="7" name="slicker" color="pink" shape="box" x="0.450" y="-0.060" z="0.6750" size="0.100"/>
  <object id="8" name="clipper" color="silver" shape="box" x="0.450" y="-0.220" z="0.6950" size="0.140"/>
  <object id="9" name="squeaker" color="yellow" shape="sphere" x="0.610" y="0.200" z="0.6600" size="0.070"/>
  <object id="10" name="squeaker" color="pink" shape="sphere" x="0.610" y="-0.010" z="0.6600" size="0.070"/>
  <object id="11" name="bandana" color="red" shape="box" x="0.610" y="-0.140" z="0.7050" size="0.160"/>
  <object id="12" name="muzzle" color="black" shape="box" x="0.610" y="-0.290" z="0.6850" size="0.120"/>
  <object id="13" name="basket" color="brown" shape="box" x="0.340" y="0.500" z="0.6500" size="0.220"/>
  <object id="14" name="basket" color="brown" shape="box" x="0.780" y="-0.470" z="0.6500" size="0.220"/>
  <object id="15" name="bowl" color="white" shape="cylinder" x="0.340" y="-0.500" z="0.6500" size="0.200"/>
  <object id="16" name="bucket" color="blue" shape="cylinder" x="0.780" y="0.440" z="0.6500" size="0.200"/>
  <object id="17" name="treat" color="brown" shape="box" x="0.310" y="-0.470" z="0.6500" size="0.050"/>
  <object id="18" name="treat" color="white" shape="box" x="0.370" y="-0.530" z="0.6500" size="0.050"/>
  <object id="19" name="squeaker" color="yellow" shape="sphere" x="0.780" y="-0.470" z="0.6600" size="0.070"/>
</semantic_map>
