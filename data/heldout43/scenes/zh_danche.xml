<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 43: 单车修理台 (Chinese values, 色 form). Front row 5 补胎片 黑/橙/黑/黑/橙; row 2 车铃 大银 6 / 小银 7 / 小蓝 8, 黑打气筒 9; row 3 刹车片 黑 10 / 黑 11, 橙链条油 12, 蓝撬胎棒 13. 黄盒子 front left (14) holding a 黑补胎片 18 and an 橙补胎片 19; TWO BLUE 桶 at the back, left (15) and right (16); 橙托盘 front right (17). -->
<semantic_map frame="robot">
  <object id="1" name="补胎片" color="黑色" shape="长方体" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="补胎片" color="橙色" shape="长方体" x="0.300" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="补胎片" color="黑色" shape="长方体" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="补胎片" color="黑色" shape="长方体" x="0.300" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="补胎片" color="橙色" shape="长方体" x="0.300" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="车铃" color="银色" shape="圆柱体" x="0.450" y="0.220" z="0.6700" size="0.090"/>
  <object id="7" name="车铃" color="银色" shape="圆柱体" x="0.450" y="0.080" z="0.6550" size="0.060"/>
  <object id="8" name="车铃" color="蓝色" shape="圆柱体" x="0.450" y="-0.060" z="0.6550" size="0.060"/>
  <object id="9" name="打气筒" color="黑色" shape="圆柱体" x="0.450" y="-0.240" z="0.7350" size="0.220"/>
  <object id="10" name="刹车片" color="黑色" shape="长方体" x="0.610" y="0.200" z="0.6500" size="0.050"/>
  <object id="11" name="刹车片" color="黑色" shape="长方体" x="0.610" y="0.070" z="0.6500" size="0.050"/>
  <object id="12" name="链条油" color="橙色" shape="圆柱体" x="0.610" y="-0.070" z="0.6800" size="0.110"/>
  <object id="13" name="撬胎棒" color="蓝色" shape="长方体" x="0.630" y="-0.235" z="0.6850" size="0.120"/>
  <object id="14" name="盒子" color="黄色" shape="长方体" x="0.370" y="0.540" z="0.6500" size="0.240"/>
  <object id="15" name="桶" color="蓝色" shape="圆柱体" x="0.800" y="0.420" z="0.6500" size="0.240"/>
  <object id="16" name="桶" color="蓝色" shape="圆柱体" x="0.800" y="-0.415" z="0.6500" size="0.240"/>
  <object id="17" name="托盘" color="橙色" shape="长方体" x="0.380" y="-0.560" z="0.6500" size="0.280"/>
  <object id="18" name="补胎片" color="黑色" shape="长方体" x="0.350" y="0.510" z="0.6500" size="0.050"/>
  <object id="19" name="补胎片" color="橙色" shape="长方体" x="0.400" y="0.570" z="0.6500" size="0.050"/>
</semantic_map>
