<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 41: ice-cream parlour topping counter. Front row 5 gummies red/orange/green/orange/yellow (one size); row 2 waffles big brown 6 / small brown 7, wafers pink 8 / white 9, an orange 10; row 3 bananas yellow 11 / green 12, marshmallows white 13 / pink 14, silver ladle 15; row 4 red cherries 16, 17. White bowl front left (18) holding an orange gummy 22 and a red cherry 23; orange tray front right (19, empty); pink bowl back left (20, empty); brown box back right (21) holding a small brown waffle 24. -->
<semantic_map frame="robot">
  <object id="1" name="gummy" color="red" shape="sphere" x="0.300" y="0.260" z="0.6400" size="0.030"/>
  <object id="2" name="gummy" color="orange" shape="sphere" x="0.300" y="0.130" z="0.6400" size="0.030"/>
  <object id="3" name="gummy" color="green" shape="sphere" x="0.300" y="0.000" z="0.6400" size="0.030"/>
  <object id="4" name="gummy" color="orange" shape="sphere" x="0.300" y="-0.130" z="0.6400" size="0.030"/>
  <object id="5" name="gummy" color="yellow" shape="sphere" x="0.300" y="-0.260" z="0.6400" size="0.030"/>
  <object id="6" name="waffle" color="brown" shape="box" x="0.450" y="0.240" z="0.7050" size="0.160"/>
  <object id="7" name="waffle" color="brown" shape="box" x="0.450" y="0.090" z="0.6750" size="0.100"/>
  <object id="8" name="wafer" color="pink" shape="box" x="0.450" y="-0.050" z="0.6650" size="0.080"/>
  <object id="9" name="wafer" color="white" shape="box" x="0.450" y="-0.180" z="0.6650" size="0.080"/>
  <object id="10" name="orange" color="orange" shape="sphere" x="0.450" y="-0.310" z="0.6625" size="0.075"/>
  <object id="11" name="banana" color="yellow" shape="cylinder" x="0.600" y="0.220" z="0.7150" size="0.180"/>
  <object id="12" name="banana" color="green" shape="cylinder" x="0.600" y="0.060" z="0.7150" size="0.180"/>
  <object id="13" name="marshmallow" color="white" shape="cylinder" x="0.600" y="-0.090" z="0.6450" size="0.040"/>
  <object id="14" name="marshmallow" color="pink" shape="cylinder" x="0.600" y="-0.200" z="0.6450" size="0.040"/>
  <object id="15" name="ladle" color="silver" shape="box" x="0.600" y="-0.340" z="0.7250" size="0.200"/>
  <object id="16" name="cherry" color="red" shape="sphere" x="0.740" y="0.100" z="0.6400" size="0.030"/>
  <object id="17" name="cherry" color="red" shape="sphere" x="0.740" y="-0.040" z="0.6400" size="0.030"/>
  <object id="18" name="bowl" color="white" shape="cylinder" x="0.330" y="0.530" z="0.6500" size="0.220"/>
  <object id="19" name="tray" color="orange" shape="box" x="0.340" y="-0.540" z="0.6500" size="0.300"/>
  <object id="20" name="bowl" color="pink" shape="cylinder" x="0.780" y="0.460" z="0.6500" size="0.220"/>
  <object id="21" name="box" color="brown" shape="box" x="0.790" y="-0.460" z="0.6500" size="0.260"/>
  <object id="22" name="gummy" color="orange" shape="sphere" x="0.310" y="0.510" z="0.6400" size="0.030"/>
  <object id="23" name="cherry" color="red" shape="sphere" x="0.350" y="0.560" z="0.6400" size="0.030"/>
  <object id="24" name="waffle" color="brown" shape="box" x="0.770" y="-0.450" z="0.6750" size="0.100"/>
</semantic_map>
