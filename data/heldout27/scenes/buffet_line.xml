<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 27: hotel breakfast buffet, crowded (15 loose). Front row 5 yogurts pink/white/pink/white/yellow; row 2 sausages big brown 6 / small brown 7 / small red 8, yellow pancake, yellow butter; row 3 brown croissants 11, 12, red jam, an orange, an orange danish. TWO SILVER TRAYS front left (16) and back right (18); brown basket front right (17) holding croissants 20, 21; white bowl back left (19) holding a white yogurt 22. -->
<semantic_map frame="robot">
  <object id="1" name="yogurt" color="pink" shape="cylinder" x="0.290" y="0.280" z="0.6600" size="0.070"/>
  <object id="2" name="yogurt" color="white" shape="cylinder" x="0.290" y="0.150" z="0.6600" size="0.070"/>
  <object id="3" name="yogurt" color="pink" shape="cylinder" x="0.290" y="0.020" z="0.6600" size="0.070"/>
  <object id="4" name="yogurt" color="white" shape="cylinder" x="0.290" y="-0.110" z="0.6600" size="0.070"/>
  <object id="5" name="yogurt" color="yellow" shape="cylinder" x="0.290" y="-0.240" z="0.6600" size="0.070"/>
  <object id="6" name="sausage" color="brown" shape="cylinder" x="0.440" y="0.270" z="0.6950" size="0.140"/>
  <object id="7" name="sausage" color="brown" shape="cylinder" x="0.440" y="0.130" z="0.6675" size="0.085"/>
  <object id="8" name="sausage" color="red" shape="cylinder" x="0.440" y="-0.010" z="0.6675" size="0.085"/>
  <object id="9" name="pancake" color="yellow" shape="cylinder" x="0.440" y="-0.160" z="0.7000" size="0.150"/>
  <object id="10" name="butter" color="yellow" shape="box" x="0.440" y="-0.300" z="0.6500" size="0.050"/>
  <object id="11" name="croissant" color="brown" shape="box" x="0.600" y="0.240" z="0.6850" size="0.120"/>
  <object id="12" name="croissant" color="brown" shape="box" x="0.600" y="0.100" z="0.6850" size="0.120"/>
  <object id="13" name="jam" color="red" shape="cylinder" x="0.600" y="-0.040" z="0.6550" size="0.060"/>
  <object id="14" name="orange" color="orange" shape="sphere" x="0.600" y="-0.180" z="0.6650" size="0.080"/>
  <object id="15" name="danish" color="orange" shape="box" x="0.600" y="-0.310" z="0.6750" size="0.100"/>
  <object id="16" name="tray" color="silver" shape="box" x="0.340" y="0.540" z="0.6500" size="0.300"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.350" y="-0.550" z="0.6500" size="0.280"/>
  <object id="18" name="tray" color="silver" shape="box" x="0.780" y="-0.420" z="0.6500" size="0.300"/>
  <object id="19" name="bowl" color="white" shape="cylinder" x="0.800" y="0.415" z="0.6500" size="0.220"/>
  <object id="20" name="croissant" color="brown" shape="box" x="0.330" y="-0.520" z="0.6850" size="0.120"/>
  <object id="21" name="croissant" color="brown" shape="box" x="0.390" y="-0.590" z="0.6850" size="0.120"/>
  <object id="22" name="yogurt" color="white" shape="cylinder" x="0.805" y="0.430" z="0.6600" size="0.070"/>
</semantic_map>
