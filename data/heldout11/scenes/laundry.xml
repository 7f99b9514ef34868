<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 11: Laundry table: front row of 5 socks (purple, white, purple, teal, white); row 2 pegs yellow big/yellow small/pink small, gloves black, maroon; row 3 white shirt, turquoise scarf, gold button. Two WHITE baskets, left front (14) and right front (15); grey bucket at the back (16) holding a purple sock (17). -->
<semantic_map frame="robot">
  <object id="1" name="sock" color="purple" shape="box" x="0.300" y="0.260" z="0.6850" size="0.120"/>
  <object id="2" name="sock" color="white" shape="box" x="0.300" y="0.130" z="0.6850" size="0.120"/>
  <object id="3" name="sock" color="purple" shape="box" x="0.300" y="0.000" z="0.6850" size="0.120"/>
  <object id="4" name="sock" color="teal" shape="box" x="0.300" y="-0.130" z="0.6850" size="0.120"/>
  <object id="5" name="sock" color="white" shape="box" x="0.300" y="-0.260" z="0.6850" size="0.120"/>
  <object id="6" name="peg" color="yellow" shape="box" x="0.450" y="0.240" z="0.6650" size="0.080"/>
  <object id="7" name="peg" color="yellow" shape="box" x="0.450" y="0.120" z="0.6500" size="0.050"/>
  <object id="8" name="peg" color="pink" shape="box" x="0.450" y="0.000" z="0.6500" size="0.050"/>
  <object id="9" name="glove" color="black" shape="box" x="0.450" y="-0.140" z="0.7250" size="0.200"/>
  <object id="10" name="glove" color="maroon" shape="box" x="0.450" y="-0.300" z="0.7250" size="0.200"/>
  <object id="11" name="shirt" color="white" shape="box" x="0.620" y="0.200" z="0.7750" size="0.300"/>
  <object id="12" name="scarf" color="turquoise" shape="box" x="0.620" y="-0.050" z="0.7500" size="0.250"/>
  <object id="13" name="button" color="gold" shape="cylinder" x="0.620" y="-0.240" z="0.6450" size="0.040"/>
  <object id="14" name="basket" color="white" shape="box" x="0.350" y="0.580" z="0.6500" size="0.300"/>
  <object id="15" name="basket" color="white" shape="box" x="0.350" y="-0.600" z="0.6500" size="0.300"/>
  <object id="16" name="bucket" color="grey" shape="cylinder" x="0.840" y="0.020" z="0.6500" size="0.240"/>
  <object id="17" name="sock" color="purple" shape="box" x="0.830" y="0.040" z="0.6850" size="0.120"/>
</semantic_map>
