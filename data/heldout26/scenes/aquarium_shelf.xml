<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 26: aquarium-supplies shelf. Front row pebbles white/grey/white/white + pink shell 5; row 2 heaters big black 6 / small black 7, green siphon 8, grey airstone 9; row 3 corals big orange 10 / small orange 11 / small pink 12, grey castle 13; back row shells white 14 / orange 15, blue airstone 16. TWO BLUE BUCKETS on the right, front 17 and back 18; white tray front left 19 holding a pink shell 21 and a white pebble 22; green box back left 20 (empty). -->
<semantic_map frame="robot">
  <object id="1" name="pebble" color="white" shape="sphere" x="0.290" y="0.230" z="0.6425" size="0.035"/>
  <object id="2" name="pebble" color="grey" shape="sphere" x="0.290" y="0.110" z="0.6425" size="0.035"/>
  <object id="3" name="pebble" color="white" shape="sphere" x="0.290" y="-0.010" z="0.6425" size="0.035"/>
  <object id="4" name="pebble" color="white" shape="sphere" x="0.290" y="-0.130" z="0.6425" size="0.035"/>
  <object id="5" name="shell" color="pink" shape="sphere" x="0.290" y="-0.250" z="0.6550" size="0.060"/>
  <object id="6" name="heater" color="black" shape="cylinder" x="0.440" y="0.250" z="0.7350" size="0.220"/>
  <object id="7" name="heater" color="black" shape="cylinder" x="0.440" y="0.080" z="0.6950" size="0.140"/>
  <object id="8" name="siphon" color="green" shape="cylinder" x="0.440" y="-0.090" z="0.7250" size="0.200"/>
  <object id="9" name="airstone" color="grey" shape="cylinder" x="0.440" y="-0.230" z="0.6475" size="0.045"/>
  <object id="10" name="coral" color="orange" shape="sphere" x="0.590" y="0.200" z="0.7000" size="0.150"/>
  <object id="11" name="coral" color="orange" shape="sphere" x="0.590" y="0.060" z="0.6700" size="0.090"/>
  <object id="12" name="coral" color="pink" shape="sphere" x="0.590" y="-0.080" z="0.6700" size="0.090"/>
  <object id="13" name="castle" color="grey" shape="box" x="0.590" y="-0.230" z="0.7050" size="0.160"/>
  <object id="14" name="shell" color="white" shape="sphere" x="0.700" y="0.160" z="0.6550" size="0.060"/>
  <object id="15" name="shell" color="orange" shape="sphere" x="0.700" y="0.020" z="0.6550" size="0.060"/>
  <object id="16" name="airstone" color="blue" shape="cylinder" x="0.700" y="-0.120" z="0.6475" size="0.045"/>
  <object id="17" name="bucket" color="blue" shape="cylinder" x="0.340" y="-0.565" z="0.6500" size="0.250"/>
  <object id="18" name="bucket" color="blue" shape="cylinder" x="0.780" y="-0.480" z="0.6500" size="0.250"/>
  <object id="19" name="tray" color="white" shape="box" x="0.345" y="0.575" z="0.6500" size="0.280"/>
  <object id="20" name="box" color="green" shape="box" x="0.790" y="0.440" z="0.6500" size="0.240"/>
  <object id="21" name="shell" color="pink" shape="sphere" x="0.325" y="0.550" z="0.6550" size="0.060"/>
  <object id="22" name="pebble" color="white" shape="sphere" x="0.375" y="0.600" z="0.6425" size="0.035"/>
</semantic_map>
