<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 39: fishing-tackle table. Front row rubber worms red 1 / green 2 / red 3 / red 4 (one size, even row); row 2 poppers big yellow 5 / small yellow 6 / small orange 7 + silver swivel 8; row 3 black headlamp 9, white bait tub 10, gold swivel 11, red headlamp 12; grey rag 13 behind the bait. TWO GREEN BOXES on the right at the same y, front (14) and back (15, holding a small yellow popper 19); grey bucket front left (16, holding a red worm 18); orange tray back left (17). -->
<semantic_map frame="robot">
  <object id="1" name="worm" color="red" shape="cylinder" x="0.300" y="0.235" z="0.6550" size="0.060"/>
  <object id="2" name="worm" color="green" shape="cylinder" x="0.300" y="0.095" z="0.6550" size="0.060"/>
  <object id="3" name="worm" color="red" shape="cylinder" x="0.300" y="-0.045" z="0.6550" size="0.060"/>
  <object id="4" name="worm" color="red" shape="cylinder" x="0.300" y="-0.185" z="0.6550" size="0.060"/>
  <object id="5" name="popper" color="yellow" shape="cylinder" x="0.455" y="0.245" z="0.6800" size="0.110"/>
  <object id="6" name="popper" color="yellow" shape="cylinder" x="0.455" y="0.100" z="0.6600" size="0.070"/>
  <object id="7" name="popper" color="orange" shape="cylinder" x="0.455" y="-0.040" z="0.6600" size="0.070"/>
  <object id="8" name="swivel" color="silver" shape="box" x="0.455" y="-0.185" z="0.6400" size="0.030"/>
  <object id="9" name="headlamp" color="black" shape="box" x="0.615" y="0.205" z="0.6850" size="0.120"/>
  <object id="10" name="bait" color="white" shape="cylinder" x="0.615" y="0.045" z="0.6750" size="0.100"/>
  <object id="11" name="swivel" color="gold" shape="box" x="0.615" y="-0.110" z="0.6400" size="0.030"/>
  <object id="12" name="headlamp" color="red" shape="box" x="0.615" y="-0.265" z="0.6850" size="0.120"/>
  <object id="13" name="rag" color="grey" shape="box" x="0.700" y="0.045" z="0.6800" size="0.110"/>
  <object id="14" name="box" color="green" shape="box" x="0.345" y="-0.505" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="green" shape="box" x="0.765" y="-0.505" z="0.6500" size="0.240"/>
  <object id="16" name="bucket" color="grey" shape="cylinder" x="0.385" y="0.505" z="0.6500" size="0.260"/>
  <object id="17" name="tray" color="orange" shape="box" x="0.775" y="0.395" z="0.6500" size="0.280"/>
  <object id="18" name="worm" color="red" shape="cylinder" x="0.395" y="0.520" z="0.6550" size="0.060"/>
  <object id="19" name="popper" color="yellow" shape="cylinder" x="0.760" y="-0.490" z="0.6600" size="0.070"/>
</semantic_map>
