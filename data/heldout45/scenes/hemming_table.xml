<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 45: hemming table. Front row 4 bobbins white/green/white/white (even, middle white = 3); row 2 pincushions big red 5 / small red 6 / small green 7, black scissors 8; row 3 buttons big green 9 / small green 10 / small white 11 / big black 12, red ribbon 13. TWO WHITE BOXES on a diagonal, front left (14) and back right (15); green bowl back left (16) holding a white bobbin 18 and a small green button 19; red basket front right (17), empty. -->
<semantic_map frame="robot">
  <object id="1" name="bobbin" color="white" shape="cylinder" x="0.310" y="0.210" z="0.6375" size="0.025"/>
  <object id="2" name="bobbin" color="green" shape="cylinder" x="0.310" y="0.090" z="0.6375" size="0.025"/>
  <object id="3" name="bobbin" color="white" shape="cylinder" x="0.310" y="-0.030" z="0.6375" size="0.025"/>
  <object id="4" name="bobbin" color="white" shape="cylinder" x="0.310" y="-0.150" z="0.6375" size="0.025"/>
  <object id="5" name="pincushion" color="red" shape="sphere" x="0.455" y="0.230" z="0.6750" size="0.100"/>
  <object id="6" name="pincushion" color="red" shape="sphere" x="0.455" y="0.080" z="0.6550" size="0.060"/>
  <object id="7" name="pincushion" color="green" shape="sphere" x="0.455" y="-0.060" z="0.6550" size="0.060"/>
  <object id="8" name="scissors" color="black" shape="box" x="0.455" y="-0.230" z="0.7250" size="0.200"/>
  <object id="9" name="button" color="green" shape="cylinder" x="0.610" y="0.200" z="0.6475" size="0.045"/>
  <object id="10" name="button" color="green" shape="cylinder" x="0.610" y="0.090" z="0.6375" size="0.025"/>
  <object id="11" name="button" color="white" shape="cylinder" x="0.610" y="-0.020" z="0.6375" size="0.025"/>
  <object id="12" name="button" color="black" shape="cylinder" x="0.610" y="-0.130" z="0.6475" size="0.045"/>
  <object id="13" name="ribbon" color="red" shape="box" x="0.610" y="-0.270" z="0.6850" size="0.120"/>
  <object id="14" name="box" color="white" shape="box" x="0.330" y="0.500" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="white" shape="box" x="0.765" y="-0.455" z="0.6500" size="0.240"/>
  <object id="16" name="bowl" color="green" shape="cylinder" x="0.790" y="0.440" z="0.6500" size="0.220"/>
  <object id="17" name="basket" color="red" shape="box" x="0.340" y="-0.500" z="0.6500" size="0.260"/>
  <object id="18" name="bobbin" color="white" shape="cylinder" x="0.770" y="0.460" z="0.6375" size="0.025"/>
  <object id="19" name="button" color="green" shape="cylinder" x="0.805" y="0.415" z="0.6375" size="0.025"/>
</semantic_map>
