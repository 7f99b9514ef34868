<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 24: camping table. Front row 4 tent pegs silver/silver/orange/silver (even); row 2 black torches big 5 / small 6, small yellow torch 7, mugs green/blue/green; row 3 green canteens big 11 / small 12, small grey canteen 13. Green bucket front right (14, holding a green mug 18 and a silver peg 19); TWO YELLOW BINS at the back, left (15) and right (16); orange tray front left (17). -->
<semantic_map frame="robot">
  <object id="1" name="peg" color="silver" shape="other" x="0.310" y="0.210" z="0.7000" size="0.150"/>
  <object id="2" name="peg" color="silver" shape="other" x="0.310" y="0.070" z="0.7000" size="0.150"/>
  <object id="3" name="peg" color="orange" shape="other" x="0.310" y="-0.070" z="0.7000" size="0.150"/>
  <object id="4" name="peg" color="silver" shape="other" x="0.310" y="-0.210" z="0.7000" size="0.150"/>
  <object id="5" name="torch" color="black" shape="cylinder" x="0.460" y="0.300" z="0.7350" size="0.220"/>
  <object id="6" name="torch" color="black" shape="cylinder" x="0.460" y="0.150" z="0.6900" size="0.130"/>
  <object id="7" name="torch" color="yellow" shape="cylinder" x="0.460" y="0.010" z="0.6900" size="0.130"/>
  <object id="8" name="mug" color="green" shape="cylinder" x="0.460" y="-0.130" z="0.6700" size="0.090"/>
  <object id="9" name="mug" color="blue" shape="cylinder" x="0.460" y="-0.260" z="0.6700" size="0.090"/>
  <object id="10" name="mug" color="green" shape="cylinder" x="0.460" y="-0.390" z="0.6700" size="0.090"/>
  <object id="11" name="canteen" color="green" shape="cylinder" x="0.620" y="0.240" z="0.7450" size="0.240"/>
  <object id="12" name="canteen" color="green" shape="cylinder" x="0.620" y="0.080" z="0.7050" size="0.160"/>
  <object id="13" name="canteen" color="grey" shape="cylinder" x="0.620" y="-0.080" z="0.7050" size="0.160"/>
  <object id="14" name="bucket" color="green" shape="cylinder" x="0.330" y="-0.550" z="0.6500" size="0.280"/>
  <object id="15" name="bin" color="yellow" shape="cylinder" x="0.780" y="0.390" z="0.6500" size="0.260"/>
  <object id="16" name="bin" color="yellow" shape="cylinder" x="0.780" y="-0.390" z="0.6500" size="0.260"/>
  <object id="17" name="tray" color="orange" shape="box" x="0.330" y="0.550" z="0.6500" size="0.300"/>
  <object id="18" name="mug" color="green" shape="cylinder" x="0.310" y="-0.520" z="0.6700" size="0.090"/>
  <object id="19" name="peg" color="silver" shape="other" x="0.360" y="-0.580" z="0.7000" size="0.150"/>
</semantic_map>
