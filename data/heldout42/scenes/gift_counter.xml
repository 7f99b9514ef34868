<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 42: museum gift-shop counter, crowded (16 loose). Front row 5 keychains red/silver/blue/red/red; row 2 snowglobes big white 6 / small white 7 / small blue 8, badges blue 9 / red 10; row 3 postcards blue 11 / green 12, red bookmark 13, grey statuette 14; back row medallions yellow 15 / silver 16. TWO WHITE BOXES on the left at the same y, front (17) and back (18, holding a blue bookmark 24); brown basket front right (19) holding a red keychain 21 and a blue postcard 22; black tray back right (20) holding a blue badge 23. -->
<semantic_map frame="robot">
  <object id="1" name="keychain" color="red" shape="box" x="0.290" y="0.270" z="0.6600" size="0.070"/>
  <object id="2" name="keychain" color="silver" shape="box" x="0.290" y="0.140" z="0.6600" size="0.070"/>
  <object id="3" name="keychain" color="blue" shape="box" x="0.290" y="0.010" z="0.6600" size="0.070"/>
  <object id="4" name="keychain" color="red" shape="box" x="0.290" y="-0.120" z="0.6600" size="0.070"/>
  <object id="5" name="keychain" color="red" shape="box" x="0.290" y="-0.250" z="0.6600" size="0.070"/>
  <object id="6" name="snowglobe" color="white" shape="sphere" x="0.440" y="0.250" z="0.6850" size="0.120"/>
  <object id="7" name="snowglobe" color="white" shape="sphere" x="0.440" y="0.110" z="0.6650" size="0.080"/>
  <object id="8" name="snowglobe" color="blue" shape="sphere" x="0.440" y="-0.030" z="0.6650" size="0.080"/>
  <object id="9" name="badge" color="blue" shape="cylinder" x="0.440" y="-0.170" z="0.6500" size="0.050"/>
  <object id="10" name="badge" color="red" shape="cylinder" x="0.440" y="-0.290" z="0.6500" size="0.050"/>
  <object id="11" name="postcard" color="blue" shape="box" x="0.590" y="0.230" z="0.7000" size="0.150"/>
  <object id="12" name="postcard" color="green" shape="box" x="0.590" y="0.060" z="0.7000" size="0.150"/>
  <object id="13" name="bookmark" color="red" shape="box" x="0.590" y="-0.100" z="0.7050" size="0.160"/>
  <object id="14" name="statuette" color="grey" shape="cylinder" x="0.590" y="-0.270" z="0.7250" size="0.200"/>
  <object id="15" name="medallion" color="yellow" shape="cylinder" x="0.730" y="0.080" z="0.6550" size="0.060"/>
  <object id="16" name="medallion" color="silver" shape="cylinder" x="0.730" y="-0.060" z="0.6550" size="0.060"/>
  <object id="17" name="box" color="white" shape="box" x="0.330" y="0.540" z="0.6500" size="0.220"/>
  <object id="18" name="box" color="white" shape="box" x="0.760" y="0.540" z="0.6500" size="0.220"/>
  <object id="19" name="basket" color="brown" shape="box" x="0.340" y="-0.550" z="0.6500" size="0.260"/>
  <object id="20" name="tray" color="black" shape="box" x="0.780" y="-0.480" z="0.6500" size="0.300"/>
  <object id="21" name="keychain" color="red" shape="box" x="0.320" y="-0.570" z="0.6600" size="0.070"/>
  <object id="22" name="postcard" color="blue" shape="box" x="0.370" y="-0.520" z="0.7000" size="0.150"/>
  <object id="23" name="badge" color="blue" shape="cylinder" x="0.790" y="-0.460" z="0.6500" size="0.050"/>
  <object id="24" name="bookmark" color="blue" shape="box" x="0.770" y="0.530" z="0.7050" size="0.160"/>
</semantic_map>
