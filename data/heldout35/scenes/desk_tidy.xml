<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 35: office desk being tidied. Front row 5 thumbtacks red/blue/red/red/yellow; row 2 styluses black/yellow (long), paperweights big green 8 / small green 9 / small white 10; back row yellow folder, brown coaster, black coaster, black dongle. TWO GREY TRAYS front left (15) and front right (16); blue box back left (17) holding a red thumbtack 19 and a small white paperweight 20; black bin back right (18) holding a green folder 21. -->
<semantic_map frame="robot">
  <object id="1" name="thumbtack" color="red" shape="cylinder" x="0.300" y="0.240" z="0.6375" size="0.025"/>
  <object id="2" name="thumbtack" color="blue" shape="cylinder" x="0.300" y="0.120" z="0.6375" size="0.025"/>
  <object id="3" name="thumbtack" color="red" shape="cylinder" x="0.300" y="0.000" z="0.6375" size="0.025"/>
  <object id="4" name="thumbtack" color="red" shape="cylinder" x="0.300" y="-0.120" z="0.6375" size="0.025"/>
  <object id="5" name="thumbtack" color="yellow" shape="cylinder" x="0.300" y="-0.240" z="0.6375" size="0.025"/>
  <object id="6" name="stylus" color="black" shape="cylinder" x="0.450" y="0.260" z="0.6950" size="0.140"/>
  <object id="7" name="stylus" color="yellow" shape="cylinder" x="0.450" y="0.110" z="0.6950" size="0.140"/>
  <object id="8" name="paperweight" color="green" shape="sphere" x="0.450" y="-0.040" z="0.6700" size="0.090"/>
  <object id="9" name="paperweight" color="green" shape="sphere" x="0.450" y="-0.170" z="0.6550" size="0.060"/>
  <object id="10" name="paperweight" color="white" shape="sphere" x="0.450" y="-0.300" z="0.6550" size="0.060"/>
  <object id="11" name="folder" color="yellow" shape="box" x="0.610" y="0.220" z="0.7050" size="0.160"/>
  <object id="12" name="coaster" color="brown" shape="cylinder" x="0.610" y="-0.020" z="0.6700" size="0.090"/>
  <object id="13" name="coaster" color="black" shape="cylinder" x="0.610" y="-0.150" z="0.6700" size="0.090"/>
  <object id="14" name="dongle" color="black" shape="box" x="0.610" y="-0.290" z="0.6500" size="0.050"/>
  <object id="15" name="tray" color="grey" shape="box" x="0.340" y="0.500" z="0.6500" size="0.240"/>
  <object id="16" name="tray" color="grey" shape="box" x="0.340" y="-0.500" z="0.6500" size="0.240"/>
  <object id="17" name="box" color="blue" shape="box" x="0.765" y="0.435" z="0.6500" size="0.220"/>
  <object id="18" name="bin" color="black" shape="cylinder" x="0.770" y="-0.430" z="0.6500" size="0.220"/>
  <object id="19" name="thumbtack" color="red" shape="cylinder" x="0.740" y="0.400" z="0.6375" size="0.025"/>
  <object id="20" name="paperweight" color="white" shape="sphere" x="0.800" y="0.460" z="0.6550" size="0.060"/>
  <object id="21" name="folder" color="green" shape="box" x="0.775" y="-0.425" z="0.7050" size="0.160"/>
</semantic_map>
