<?xml version="1.0" encoding="utf-8"?>
<!-- Shelf (English values, names the lexicon learnt in session 6 so that Chinese users can say
     them: jar/罐子, kettle/水壶, walnut/核桃, lychee/荔枝, yam/红薯): a big brown jar and a small
     green jar in front, walnuts 4-5, a kettle, a row of three lychees, a yam; a walnut 10 inside
     the white bowl 12 (back); a white basket 11 front-left, a black bin 13 front-right (two
     white containers of two kinds: "the white one" is a choice).
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="jar"     color="brown"  shape="cylinder" x="0.320" y="0.220"  z="0.6800" size="0.110"/>
  <object id="2"  name="jar"     color="green"  shape="cylinder" x="0.320" y="0.050"  z="0.6650" size="0.080"/>
  <object id="3"  name="kettle"  color="silver" shape="cylinder" x="0.550" y="0.200"  z="0.7000" size="0.150"/>
  <object id="4"  name="walnut"  color="brown"  shape="sphere"   x="0.300" y="-0.100" z="0.6425" size="0.035"/>
  <object id="5"  name="walnut"  color="brown"  shape="sphere"   x="0.300" y="-0.180" z="0.6425" size="0.035"/>
  <object id="6"  name="lychee"  color="red"    shape="sphere"   x="0.450" y="-0.050" z="0.6425" size="0.035"/>
  <object id="7"  name="lychee"  color="red"    shape="sphere"   x="0.450" y="-0.150" z="0.6425" size="0.035"/>
  <object id="8"  name="lychee"  color="red"    shape="sphere"   x="0.450" y="-0.250" z="0.6425" size="0.035"/>
  <object id="9"  name="yam"     color="red"    shape="box"      x="0.580" y="-0.150" z="0.6850" size="0.120"/>
  <object id="10" name="walnut"  color="brown"  shape="sphere"   x="0.780" y="0.000"  z="0.6675" size="0.035"/>
  <object id="11" name="basket"  color="white"  shape="box"      x="0.320" y="0.550"  z="0.6500" size="0.280"/>
  <object id="12" name="bowl"    color="white"  shape="cylinder" x="0.780" y="0.000"  z="0.6500" size="0.200"/>
  <object id="13" name="bin"     color="black"  shape="box"      x="0.320" y="-0.550" z="0.6500" size="0.260"/>
</semantic_map>
