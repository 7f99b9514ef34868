<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 36: hotel minibar restock trolley. Front row 5 sodas red/red/silver/red/green; row 2 beers big brown 6 / small brown 7 / small green 8, chocolates brown 9 / white 10; row 3 wines red 11 / white 12, yellow crackers 13, 14. Red box front left (15) holding a green soda 19 and a brown chocolate 20; TWO BLACK BASKETS on the right, front (16) and back (17, holding a small brown beer 21); white bin back left (18). -->
<semantic_map frame="robot">
  <object id="1" name="soda" color="red" shape="cylinder" x="0.300" y="0.260" z="0.6600" size="0.070"/>
  <object id="2" name="soda" color="red" shape="cylinder" x="0.300" y="0.120" z="0.6600" size="0.070"/>
  <object id="3" name="soda" color="silver" shape="cylinder" x="0.300" y="-0.020" z="0.6600" size="0.070"/>
  <object id="4" name="soda" color="red" shape="cylinder" x="0.300" y="-0.160" z="0.6600" size="0.070"/>
  <object id="5" name="soda" color="green" shape="cylinder" x="0.300" y="-0.300" z="0.6600" size="0.070"/>
  <object id="6" name="beer" color="brown" shape="bottle" x="0.450" y="0.250" z="0.7150" size="0.180"/>
  <object id="7" name="beer" color="brown" shape="bottle" x="0.450" y="0.100" z="0.6850" size="0.120"/>
  <object id="8" name="beer" color="green" shape="bottle" x="0.450" y="-0.050" z="0.6850" size="0.120"/>
  <object id="9" name="chocolate" color="brown" shape="box" x="0.450" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="chocolate" color="white" shape="box" x="0.450" y="-0.340" z="0.6750" size="0.100"/>
  <object id="11" name="wine" color="red" shape="bottle" x="0.600" y="0.220" z="0.7050" size="0.160"/>
  <object id="12" name="wine" color="white" shape="bottle" x="0.600" y="0.060" z="0.7050" size="0.160"/>
  <object id="13" name="cracker" color="yellow" shape="box" x="0.600" y="-0.100" z="0.6650" size="0.080"/>
  <object id="14" name="cracker" color="yellow" shape="box" x="0.600" y="-0.250" z="0.6650" size="0.080"/>
  <object id="15" name="box" color="red" shape="box" x="0.330" y="0.520" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="black" shape="box" x="0.320" y="-0.520" z="0.6500" size="0.280"/>
  <object id="17" name="basket" color="black" shape="box" x="0.760" y="-0.500" z="0.6500" size="0.280"/>
  <object id="18" name="bin" color="white" shape="cylinder" x="0.770" y="0.460" z="0.6500" size="0.260"/>
  <object id="19" name="soda" color="green" shape="cylinder" x="0.300" y="0.490" z="0.6600" size="0.070"/>
  <object id="20" name="chocolate" color="brown" shape="box" x="0.370" y="0.560" z="0.6750" size="0.100"/>
  <object id="21" name="beer" color="brown" shape="bottle" x="0.740" y="-0.470" z="0.6850" size="0.120"/>
</semantic_map>
