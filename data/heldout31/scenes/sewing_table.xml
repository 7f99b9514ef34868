<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 31: sewing table. Front row 5 spools red/blue/red/white/red; row 2 hoops big brown 6 / small brown 7 / small white 8, silver needle 9; row 3 skeins blue/red/green, silver buckle, red swatch. TWO BROWN BASKETS on the left at the same y, front (15) and back (16); blue bowl front right (17) holding a red spool 19 and a silver buckle 20; white box back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="spool" color="red" shape="cylinder" x="0.280" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="spool" color="blue" shape="cylinder" x="0.280" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="spool" color="red" shape="cylinder" x="0.280" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="spool" color="white" shape="cylinder" x="0.280" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="spool" color="red" shape="cylinder" x="0.280" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="hoop" color="brown" shape="cylinder" x="0.430" y="0.230" z="0.7350" size="0.220"/>
  <object id="7" name="hoop" color="brown" shape="cylinder" x="0.430" y="0.040" z="0.6950" size="0.140"/>
  <object id="8" name="hoop" color="white" shape="cylinder" x="0.430" y="-0.120" z="0.6950" size="0.140"/>
  <object id="9" name="needle" color="silver" shape="cylinder" x="0.430" y="-0.260" z="0.6550" size="0.060"/>
  <object id="10" name="skein" color="blue" shape="sphere" x="0.580" y="0.220" z="0.6750" size="0.100"/>
  <object id="11" name="skein" color="red" shape="sphere" x="0.580" y="0.090" z="0.6750" size="0.100"/>
  <object id="12" name="skein" color="green" shape="sphere" x="0.580" y="-0.040" z="0.6750" size="0.100"/>
  <object id="13" name="buckle" color="silver" shape="box" x="0.580" y="-0.170" z="0.6500" size="0.050"/>
  <object id="14" name="swatch" color="red" shape="box" x="0.580" y="-0.300" z="0.6850" size="0.120"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.320" y="0.540" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.740" y="0.540" z="0.6500" size="0.260"/>
  <object id="17" name="bowl" color="blue" shape="cylinder" x="0.330" y="-0.530" z="0.6500" size="0.200"/>
  <object id="18" name="box" color="white" shape="box" x="0.760" y="-0.450" z="0.6500" size="0.240"/>
  <object id="19" name="spool" color="red" shape="cylinder" x="0.310" y="-0.510" z="0.6500" size="0.050"/>
  <object id="20" name="buckle" color="silver" shape="box" x="0.350" y="-0.560" z="0.6500" size="0.050"/>
</semantic_map>
