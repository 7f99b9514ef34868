<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 17: picnic blanket: front row of 4 napkins + small cheese, sandwiches big/small/small + big cheese, thermoses red/silver + baguette; two white trays (front left, back right), brown basket back left with a white napkin inside -->
<semantic_map frame="robot">
  <object id="1" name="napkin" color="red" shape="box" x="0.320" y="0.200" z="0.6850" size="0.120"/>
  <object id="2" name="napkin" color="white" shape="box" x="0.320" y="0.070" z="0.6850" size="0.120"/>
  <object id="3" name="napkin" color="red" shape="box" x="0.320" y="-0.060" z="0.6850" size="0.120"/>
  <object id="4" name="napkin" color="blue" shape="box" x="0.320" y="-0.190" z="0.6850" size="0.120"/>
  <object id="5" name="cheese" color="yellow" shape="box" x="0.320" y="-0.330" z="0.6550" size="0.060"/>
  <object id="6" name="sandwich" color="white" shape="box" x="0.480" y="0.220" z="0.6950" size="0.140"/>
  <object id="7" name="sandwich" color="white" shape="box" x="0.480" y="0.060" z="0.6700" size="0.090"/>
  <object id="8" name="sandwich" color="white" shape="box" x="0.480" y="-0.070" z="0.6700" size="0.090"/>
  <object id="9" name="cheese" color="yellow" shape="box" x="0.480" y="-0.220" z="0.6750" size="0.100"/>
  <object id="10" name="thermos" color="red" shape="cylinder" x="0.680" y="0.170" z="0.7000" size="0.150"/>
  <object id="11" name="thermos" color="silver" shape="cylinder" x="0.680" y="0.020" z="0.7000" size="0.150"/>
  <object id="12" name="baguette" color="brown" shape="cylinder" x="0.680" y="-0.240" z="0.7650" size="0.280"/>
  <object id="13" name="tray" color="white" shape="box" x="0.360" y="0.520" z="0.6500" size="0.280"/>
  <object id="14" name="tray" color="white" shape="box" x="0.720" y="-0.540" z="0.6500" size="0.280"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.860" y="0.320" z="0.6500" size="0.300"/>
  <object id="16" name="napkin" color="white" shape="box" x="0.850" y="0.310" z="0.6850" size="0.120"/>
</semantic_map>
