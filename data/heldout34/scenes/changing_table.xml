<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 34: baby-changing table. Front row 4 booties pink/blue/pink/pink + white mitten 5; row 2 diapers big white 6 / small white 7, onesies pink 8 / white 9; row 3 beanies yellow 10 / pink 11, white swaddle 12, small white diaper 13. TWO PINK BASKETS in front at the same x, left (14) and right (15, holding a pink bootie 18); white bin at the back (16) holding a small white diaper 19; blue tray back left (17). -->
<semantic_map frame="robot">
  <object id="1" name="bootie" color="pink" shape="box" x="0.300" y="0.260" z="0.6600" size="0.070"/>
  <object id="2" name="bootie" color="blue" shape="box" x="0.300" y="0.130" z="0.6600" size="0.070"/>
  <object id="3" name="bootie" color="pink" shape="box" x="0.300" y="0.010" z="0.6600" size="0.070"/>
  <object id="4" name="bootie" color="pink" shape="box" x="0.300" y="-0.110" z="0.6600" size="0.070"/>
  <object id="5" name="mitten" color="white" shape="box" x="0.300" y="-0.240" z="0.6550" size="0.060"/>
  <object id="6" name="diaper" color="white" shape="box" x="0.450" y="0.230" z="0.7050" size="0.160"/>
  <object id="7" name="diaper" color="white" shape="box" x="0.450" y="0.070" z="0.6800" size="0.110"/>
  <object id="8" name="onesie" color="pink" shape="box" x="0.450" y="-0.080" z="0.6950" size="0.140"/>
  <object id="9" name="onesie" color="white" shape="box" x="0.450" y="-0.230" z="0.6950" size="0.140"/>
  <object id="10" name="beanie" color="yellow" shape="sphere" x="0.620" y="0.200" z="0.6700" size="0.090"/>
  <object id="11" name="beanie" color="pink" shape="sphere" x="0.620" y="0.060" z="0.6700" size="0.090"/>
  <object id="12" name="swaddle" color="white" shape="box" x="0.620" y="-0.110" z="0.7150" size="0.180"/>
  <object id="13" name="diaper" color="white" shape="box" x="0.620" y="-0.290" z="0.6800" size="0.110"/>
  <object id="14" name="basket" color="pink" shape="box" x="0.330" y="0.550" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="pink" shape="box" x="0.330" y="-0.550" z="0.6500" size="0.260"/>
  <object id="16" name="bin" color="white" shape="cylinder" x="0.800" y="0.000" z="0.6500" size="0.220"/>
  <object id="17" name="tray" color="blue" shape="box" x="0.780" y="0.420" z="0.6500" size="0.260"/>
  <object id="18" name="bootie" color="pink" shape="box" x="0.320" y="-0.530" z="0.6600" size="0.070"/>
  <object id="19" name="diaper" color="white" shape="box" x="0.790" y="0.020" z="0.6800" size="0.110"/>
</semantic_map>
