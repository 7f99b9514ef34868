<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 30: electronics rework bench, crowded (16 loose). Front row of 6 blade fuses red/blue/red/yellow/red/blue; row 2 capacitors big blue 7 / small blue 8 / small black 9 / big black 10 + big silver solder spool 11; row 3 green inductor, black heatsink, white connectors 14, 15, small silver spool 16. TWO GREY BINS: left, mid-depth (17, holding a white connector 23) and front right (18); black tray back right (19) holding a small blue capacitor 21 and a red fuse 22; blue box back left (20). -->
<semantic_map frame="robot">
  <object id="1" name="fuse" color="red" shape="box" x="0.290" y="0.300" z="0.6400" size="0.030"/>
  <object id="2" name="fuse" color="blue" shape="box" x="0.290" y="0.180" z="0.6400" size="0.030"/>
  <object id="3" name="fuse" color="red" shape="box" x="0.290" y="0.060" z="0.6400" size="0.030"/>
  <object id="4" name="fuse" color="yellow" shape="box" x="0.290" y="-0.060" z="0.6400" size="0.030"/>
  <object id="5" name="fuse" color="red" shape="box" x="0.290" y="-0.180" z="0.6400" size="0.030"/>
  <object id="6" name="fuse" color="blue" shape="box" x="0.290" y="-0.300" z="0.6400" size="0.030"/>
  <object id="7" name="capacitor" color="blue" shape="cylinder" x="0.430" y="0.280" z="0.6700" size="0.090"/>
  <object id="8" name="capacitor" color="blue" shape="cylinder" x="0.430" y="0.140" z="0.6500" size="0.050"/>
  <object id="9" name="capacitor" color="black" shape="cylinder" x="0.430" y="0.000" z="0.6500" size="0.050"/>
  <object id="10" name="capacitor" color="black" shape="cylinder" x="0.430" y="-0.140" z="0.6700" size="0.090"/>
  <object id="11" name="spool" color="silver" shape="cylinder" x="0.430" y="-0.290" z="0.6800" size="0.110"/>
  <object id="12" name="inductor" color="green" shape="cylinder" x="0.580" y="0.250" z="0.6450" size="0.040"/>
  <object id="13" name="heatsink" color="black" shape="box" x="0.580" y="0.110" z="0.6650" size="0.080"/>
  <object id="14" name="connector" color="white" shape="box" x="0.580" y="-0.030" z="0.6500" size="0.050"/>
  <object id="15" name="connector" color="white" shape="box" x="0.580" y="-0.160" z="0.6500" size="0.050"/>
  <object id="16" name="spool" color="silver" shape="cylinder" x="0.580" y="-0.300" z="0.6600" size="0.070"/>
  <object id="17" name="bin" color="grey" shape="box" x="0.550" y="0.500" z="0.6500" size="0.240"/>
  <object id="18" name="bin" color="grey" shape="box" x="0.320" y="-0.500" z="0.6500" size="0.240"/>
  <object id="19" name="tray" color="black" shape="box" x="0.790" y="-0.380" z="0.6500" size="0.300"/>
  <object id="20" name="box" color="blue" shape="box" x="0.800" y="0.300" z="0.6500" size="0.220"/>
  <object id="21" name="capacitor" color="blue" shape="cylinder" x="0.770" y="-0.350" z="0.6500" size="0.050"/>
  <object id="22" name="fuse" color="red" shape="box" x="0.820" y="-0.420" z="0.6400" size="0.030"/>
  <object id="23" name="connector" color="white" shape="box" x="0.540" y="0.520" z="0.6500" size="0.050"/>
</semantic_map>
