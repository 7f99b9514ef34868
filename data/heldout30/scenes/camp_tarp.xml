<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 30: camping gear on a tarp. A COLUMN of 4 tent pegs along the left edge (same y), front to back silver 1 / orange 2 / silver 3 / silver 4; front row cups silver/blue/silver; torches big black 8 / small black 9 / small yellow 10 + orange spork 11; stuff sacks red/green/red. TWO BLUE BUCKETS on the right, same y, front (15) and back (16, holding a green sack 20); brown basket at the back (17, holding a silver cup 18 and an orange peg 19). -->
<semantic_map frame="robot">
  <object id="1" name="peg" color="silver" shape="cylinder" x="0.300" y="0.440" z="0.7050" size="0.160"/>
  <object id="2" name="peg" color="orange" shape="cylinder" x="0.420" y="0.440" z="0.7050" size="0.160"/>
  <object id="3" name="peg" color="silver" shape="cylinder" x="0.540" y="0.440" z="0.7050" size="0.160"/>
  <object id="4" name="peg" color="silver" shape="cylinder" x="0.660" y="0.440" z="0.7050" size="0.160"/>
  <object id="5" name="cup" color="silver" shape="cylinder" x="0.300" y="0.210" z="0.6700" size="0.090"/>
  <object id="6" name="cup" color="blue" shape="cylinder" x="0.300" y="0.060" z="0.6700" size="0.090"/>
  <object id="7" name="cup" color="silver" shape="cylinder" x="0.300" y="-0.080" z="0.6700" size="0.090"/>
  <object id="8" name="torch" color="black" shape="cylinder" x="0.460" y="0.200" z="0.7250" size="0.200"/>
  <object id="9" name="torch" color="black" shape="cylinder" x="0.460" y="0.040" z="0.6850" size="0.120"/>
  <object id="10" name="torch" color="yellow" shape="cylinder" x="0.460" y="-0.110" z="0.6850" size="0.120"/>
  <object id="11" name="spork" color="orange" shape="box" x="0.460" y="-0.260" z="0.7050" size="0.160"/>
  <object id="12" name="sack" color="red" shape="box" x="0.620" y="0.220" z="0.7050" size="0.160"/>
  <object id="13" name="sack" color="green" shape="box" x="0.620" y="0.060" z="0.7050" size="0.160"/>
  <object id="14" name="sack" color="red" shape="box" x="0.620" y="-0.100" z="0.7050" size="0.160"/>
  <object id="15" name="bucket" color="blue" shape="cylinder" x="0.340" y="-0.420" z="0.6500" size="0.240"/>
  <object id="16" name="bucket" color="blue" shape="cylinder" x="0.700" y="-0.420" z="0.6500" size="0.240"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.800" y="0.150" z="0.6500" size="0.260"/>
  <object id="18" name="cup" color="silver" shape="cylinder" x="0.790" y="0.120" z="0.6700" size="0.090"/>
  <object id="19" name="peg" color="orange" shape="cylinder" x="0.820" y="0.190" z="0.7050" size="0.160"/>
  <object id="20" name="sack" color="green" shape="box" x="0.700" y="-0.400" z="0.7050" size="0.160"/>
</semantic_map>
