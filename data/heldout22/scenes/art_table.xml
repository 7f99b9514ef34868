<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 22: primary-school art table (crowded, 14 loose). Front row 5 crayons red/blue/red/yellow/blue; row 2 pompoms big pink 6 / small pink 7 / small yellow 8, pots big red 9 / small red 10; row 3 paintbrushes yellow 11 / blue 12, white palette 13, white chalk 14. TWO YELLOW TRAYS front left (15) and front right (16); red box back left (17) holding a blue crayon 19 and a small yellow pompom 20; blue bucket back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="crayon" color="red" shape="cylinder" x="0.290" y="0.255" z="0.6700" size="0.090"/>
  <object id="2" name="crayon" color="blue" shape="cylinder" x="0.290" y="0.125" z="0.6700" size="0.090"/>
  <object id="3" name="crayon" color="red" shape="cylinder" x="0.290" y="-0.005" z="0.6700" size="0.090"/>
  <object id="4" name="crayon" color="yellow" shape="cylinder" x="0.290" y="-0.135" z="0.6700" size="0.090"/>
  <object id="5" name="crayon" color="blue" shape="cylinder" x="0.290" y="-0.265" z="0.6700" size="0.090"/>
  <object id="6" name="pompom" color="pink" shape="sphere" x="0.440" y="0.250" z="0.6650" size="0.080"/>
  <object id="7" name="pompom" color="pink" shape="sphere" x="0.440" y="0.120" z="0.6475" size="0.045"/>
  <object id="8" name="pompom" color="yellow" shape="sphere" x="0.440" y="-0.010" z="0.6475" size="0.045"/>
  <object id="9" name="pot" color="red" shape="cylinder" x="0.440" y="-0.150" z="0.6800" size="0.110"/>
  <object id="10" name="pot" color="red" shape="cylinder" x="0.440" y="-0.285" z="0.6600" size="0.070"/>
  <object id="11" name="paintbrush" color="yellow" shape="cylinder" x="0.590" y="0.235" z="0.7150" size="0.180"/>
  <object id="12" name="paintbrush" color="blue" shape="cylinder" x="0.590" y="0.085" z="0.7150" size="0.180"/>
  <object id="13" name="palette" color="white" shape="box" x="0.590" y="-0.080" z="0.7350" size="0.220"/>
  <object id="14" name="chalk" color="white" shape="box" x="0.590" y="-0.235" z="0.6650" size="0.080"/>
  <object id="15" name="tray" color="yellow" shape="box" x="0.335" y="0.565" z="0.6500" size="0.260"/>
  <object id="16" name="tray" color="yellow" shape="box" x="0.335" y="-0.575" z="0.6500" size="0.260"/>
  <object id="17" name="box" color="red" shape="box" x="0.785" y="0.405" z="0.6500" size="0.260"/>
  <object id="18" name="bucket" color="blue" shape="cylinder" x="0.790" y="-0.415" z="0.6500" size="0.240"/>
  <object id="19" name="crayon" color="blue" shape="cylinder" x="0.765" y="0.435" z="0.6700" size="0.090"/>
  <object id="20" name="pompom" color="yellow" shape="sphere" x="0.805" y="0.370" z="0.6475" size="0.045"/>
</semantic_map>
