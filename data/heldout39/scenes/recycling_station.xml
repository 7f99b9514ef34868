<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 39: recycling sorting station, crowded (16 loose). Front row caps blue 1 / red 2 / white 3 / blue 4 / blue 5 (one size); row 2 jugs big white 6 / small white 7 / small green 8 + grey newspaper 9; row 3 brown corks 10, 11, silver foil 12, magazines yellow 13 / red 14; row 4 flyers white 15 / yellow 16. TWO YELLOW BINS front left (17, holding a blue cap 21) and front right (18); blue bin back left (19, holding a grey newspaper 23); green bin back right (20, holding a small green jug 22). -->
<semantic_map frame="robot">
  <object id="1" name="cap" color="blue" shape="cylinder" x="0.290" y="0.260" z="0.6450" size="0.040"/>
  <object id="2" name="cap" color="red" shape="cylinder" x="0.290" y="0.130" z="0.6450" size="0.040"/>
  <object id="3" name="cap" color="white" shape="cylinder" x="0.290" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="cap" color="blue" shape="cylinder" x="0.290" y="-0.130" z="0.6450" size="0.040"/>
  <object id="5" name="cap" color="blue" shape="cylinder" x="0.290" y="-0.260" z="0.6450" size="0.040"/>
  <object id="6" name="jug" color="white" shape="cylinder" x="0.440" y="0.235" z="0.7250" size="0.200"/>
  <object id="7" name="jug" color="white" shape="cylinder" x="0.440" y="0.065" z="0.6850" size="0.120"/>
  <object id="8" name="jug" color="green" shape="cylinder" x="0.440" y="-0.085" z="0.6850" size="0.120"/>
  <object id="9" name="newspaper" color="grey" shape="box" x="0.440" y="-0.255" z="0.7450" size="0.240"/>
  <object id="10" name="cork" color="brown" shape="cylinder" x="0.600" y="0.225" z="0.6450" size="0.040"/>
  <object id="11" name="cork" color="brown" shape="cylinder" x="0.600" y="0.115" z="0.6450" size="0.040"/>
  <object id="12" name="foil" color="silver" shape="sphere" x="0.600" y="-0.015" z="0.6700" size="0.090"/>
  <object id="13" name="magazine" color="yellow" shape="box" x="0.600" y="-0.165" z="0.7250" size="0.200"/>
  <object id="14" name="magazine" color="red" shape="box" x="0.600" y="-0.335" z="0.7250" size="0.200"/>
  <object id="15" name="flyer" color="white" shape="box" x="0.735" y="0.085" z="0.7000" size="0.150"/>
  <object id="16" name="flyer" color="yellow" shape="box" x="0.735" y="-0.085" z="0.7000" size="0.150"/>
  <object id="17" name="bin" color="yellow" shape="cylinder" x="0.330" y="0.525" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="yellow" shape="cylinder" x="0.330" y="-0.540" z="0.6500" size="0.260"/>
  <object id="19" name="bin" color="blue" shape="cylinder" x="0.765" y="0.405" z="0.6500" size="0.280"/>
  <object id="20" name="bin" color="green" shape="cylinder" x="0.780" y="-0.445" z="0.6500" size="0.260"/>
  <object id="21" name="cap" color="blue" shape="cylinder" x="0.320" y="0.545" z="0.6450" size="0.040"/>
  <object id="22" name="jug" color="green" shape="cylinder" x="0.790" y="-0.430" z="0.6850" size="0.120"/>
  <object id="23" name="newspaper" color="grey" shape="box" x="0.775" y="0.385" z="0.7450" size="0.240"/>
</semantic_map>
