<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 14: Children's craft table: front row of 4 feathers (red, yellow, red, purple; one size); row 2 pompoms big pink / small pink / small orange, glitter tubes gold/silver; row 3 clay pots red/blue, stickers orange/yellow. TWO YELLOW baskets, one front left (14) and one back right (15); purple bowl (back left) holding a small orange pompom (17) and a red feather (18). -->
<semantic_map frame="robot">
  <object id="1" name="feather" color="red" shape="box" x="0.300" y="0.210" z="0.7000" size="0.150"/>
  <object id="2" name="feather" color="yellow" shape="box" x="0.300" y="0.070" z="0.7000" size="0.150"/>
  <object id="3" name="feather" color="red" shape="box" x="0.300" y="-0.070" z="0.7000" size="0.150"/>
  <object id="4" name="feather" color="purple" shape="box" x="0.300" y="-0.210" z="0.7000" size="0.150"/>
  <object id="5" name="pompom" color="pink" shape="sphere" x="0.450" y="0.240" z="0.6550" size="0.060"/>
  <object id="6" name="pompom" color="pink" shape="sphere" x="0.450" y="0.130" z="0.6425" size="0.035"/>
  <object id="7" name="pompom" color="orange" shape="sphere" x="0.450" y="0.020" z="0.6425" size="0.035"/>
  <object id="8" name="glitter" color="gold" shape="cylinder" x="0.450" y="-0.120" z="0.6750" size="0.100"/>
  <object id="9" name="glitter" color="silver" shape="cylinder" x="0.450" y="-0.250" z="0.6750" size="0.100"/>
  <object id="10" name="clay" color="red" shape="cylinder" x="0.600" y="0.200" z="0.6650" size="0.080"/>
  <object id="11" name="clay" color="blue" shape="cylinder" x="0.600" y="0.060" z="0.6650" size="0.080"/>
  <object id="12" name="sticker" color="orange" shape="box" x="0.600" y="-0.080" z="0.6550" size="0.060"/>
  <object id="13" name="sticker" color="yellow" shape="box" x="0.600" y="-0.220" z="0.6550" size="0.060"/>
  <object id="14" name="basket" color="yellow" shape="box" x="0.300" y="0.550" z="0.6500" size="0.280"/>
  <object id="15" name="basket" color="yellow" shape="box" x="0.720" y="-0.520" z="0.6500" size="0.280"/>
  <object id="16" name="bowl" color="purple" shape="cylinder" x="0.800" y="0.200" z="0.6500" size="0.200"/>
  <object id="17" name="pompom" color="orange" shape="sphere" x="0.800" y="0.220" z="0.6425" size="0.035"/>
  <object id="18" name="feather" color="red" shape="box" x="0.810" y="0.170" z="0.7000" size="0.150"/>
</semantic_map>
