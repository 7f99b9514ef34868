<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 33: pharmacy counter (en, crowded, 15 loose). Front row 5 blisters silver/blue/silver/green/silver; row 2 creams big white 6 / small white 7 / small pink 8, blue sanitizer 9; row 3 tinctures brown 10 / brown 11 / green 12, black sling 13; back row pills blue 14 / white 15. Pink basket front left (16, empty); TWO BLUE TRAYS on the right, front (17) and back (18); white bin back left (19) holding a silver blister 20 and a small white cream 21. -->
<semantic_map frame="robot">
  <object id="1" name="blister" color="silver" shape="box" x="0.290" y="0.260" z="0.6600" size="0.070"/>
  <object id="2" name="blister" color="blue" shape="box" x="0.290" y="0.130" z="0.6600" size="0.070"/>
  <object id="3" name="blister" color="silver" shape="box" x="0.290" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="blister" color="green" shape="box" x="0.290" y="-0.130" z="0.6600" size="0.070"/>
  <object id="5" name="blister" color="silver" shape="box" x="0.290" y="-0.260" z="0.6600" size="0.070"/>
  <object id="6" name="cream" color="white" shape="cylinder" x="0.440" y="0.250" z="0.6850" size="0.120"/>
  <object id="7" name="cream" color="white" shape="cylinder" x="0.440" y="0.110" z="0.6600" size="0.070"/>
  <object id="8" name="cream" color="pink" shape="cylinder" x="0.440" y="-0.030" z="0.6600" size="0.070"/>
  <object id="9" name="sanitizer" color="blue" shape="cylinder" x="0.440" y="-0.190" z="0.7150" size="0.180"/>
  <object id="10" name="tincture" color="brown" shape="cylinder" x="0.590" y="0.210" z="0.6700" size="0.090"/>
  <object id="11" name="tincture" color="brown" shape="cylinder" x="0.590" y="0.080" z="0.6700" size="0.090"/>
  <object id="12" name="tincture" color="green" shape="cylinder" x="0.590" y="-0.050" z="0.6700" size="0.090"/>
  <object id="13" name="sling" color="black" shape="box" x="0.590" y="-0.220" z="0.7450" size="0.240"/>
  <object id="14" name="pill" color="blue" shape="sphere" x="0.730" y="0.060" z="0.6400" size="0.030"/>
  <object id="15" name="pill" color="white" shape="sphere" x="0.730" y="-0.080" z="0.6400" size="0.030"/>
  <object id="16" name="basket" color="pink" shape="box" x="0.330" y="0.530" z="0.6500" size="0.240"/>
  <object id="17" name="tray" color="blue" shape="box" x="0.340" y="-0.530" z="0.6500" size="0.280"/>
  <object id="18" name="tray" color="blue" shape="box" x="0.770" y="-0.470" z="0.6500" size="0.280"/>
  <object id="19" name="bin" color="white" shape="cylinder" x="0.770" y="0.440" z="0.6500" size="0.260"/>
  <object id="20" name="blister" color="silver" shape="box" x="0.745" y="0.415" z="0.6600" size="0.070"/>
  <object id="21" name="cream" color="white" shape="cylinder" x="0.800" y="0.470" z="0.6600" size="0.070"/>
</semantic_map>
