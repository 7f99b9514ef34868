<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 24: florist's bench. Front row 5 roses red/white/red/pink/red (one size); row 2 tulips yellow/red/yellow, blue vases big 9 / small 10; row 3 ribbons red/white, flowerpots big brown 13 / small brown 14 / small white 15. TWO GREEN BUCKETS at the back, left (16, holding a yellow tulip 22) and right (17); brown basket front right (18, holding a red rose 20 and a white ribbon 21); white box front left (19). -->
<semantic_map frame="robot">
  <object id="1" name="rose" color="red" shape="cylinder" x="0.290" y="0.250" z="0.7150" size="0.180"/>
  <object id="2" name="rose" color="white" shape="cylinder" x="0.290" y="0.125" z="0.7150" size="0.180"/>
  <object id="3" name="rose" color="red" shape="cylinder" x="0.290" y="0.000" z="0.7150" size="0.180"/>
  <object id="4" name="rose" color="pink" shape="cylinder" x="0.290" y="-0.125" z="0.7150" size="0.180"/>
  <object id="5" name="rose" color="red" shape="cylinder" x="0.290" y="-0.250" z="0.7150" size="0.180"/>
  <object id="6" name="tulip" color="yellow" shape="cylinder" x="0.445" y="0.250" z="0.7050" size="0.160"/>
  <object id="7" name="tulip" color="red" shape="cylinder" x="0.445" y="0.110" z="0.7050" size="0.160"/>
  <object id="8" name="tulip" color="yellow" shape="cylinder" x="0.445" y="-0.030" z="0.7050" size="0.160"/>
  <object id="9" name="vase" color="blue" shape="cylinder" x="0.445" y="-0.180" z="0.7450" size="0.240"/>
  <object id="10" name="vase" color="blue" shape="cylinder" x="0.445" y="-0.340" z="0.7000" size="0.150"/>
  <object id="11" name="ribbon" color="red" shape="cylinder" x="0.600" y="0.260" z="0.6650" size="0.080"/>
  <object id="12" name="ribbon" color="white" shape="cylinder" x="0.600" y="0.120" z="0.6650" size="0.080"/>
  <object id="13" name="flowerpot" color="brown" shape="cylinder" x="0.600" y="-0.030" z="0.7150" size="0.180"/>
  <object id="14" name="flowerpot" color="brown" shape="cylinder" x="0.600" y="-0.180" z="0.6800" size="0.110"/>
  <object id="15" name="flowerpot" color="white" shape="cylinder" x="0.600" y="-0.320" z="0.6800" size="0.110"/>
  <object id="16" name="bucket" color="green" shape="cylinder" x="0.770" y="0.400" z="0.6500" size="0.280"/>
  <object id="17" name="bucket" color="green" shape="cylinder" x="0.770" y="-0.400" z="0.6500" size="0.280"/>
  <object id="18" name="basket" color="brown" shape="box" x="0.330" y="-0.560" z="0.6500" size="0.300"/>
  <object id="19" name="box" color="white" shape="box" x="0.340" y="0.540" z="0.6500" size="0.260"/>
  <object id="20" name="rose" color="red" shape="cylinder" x="0.300" y="-0.520" z="0.7150" size="0.180"/>
  <object id="21" name="ribbon" color="white" shape="cylinder" x="0.370" y="-0.600" z="0.6650" size="0.080"/>
  <object id="22" name="tulip" color="yellow" shape="cylinder" x="0.780" y="0.430" z="0.7050" size="0.160"/>
</semantic_map>
