<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 41: 幼儿园点心桌 (Chinese values), crowded (18 loose). Front row 5 圣女果 红/黄/红/红/黄 (one size); row 2 米饼 大白 6 / 小白 7 / 小黄 8, 水杯 蓝 9 / 绿 10; row 3 奶片 白 11 / 白 12 / 粉 13, 黄围嘴 14; row 4 果泥 绿 15 / 橙 16, 橘子 橙 17 / 绿 18. 蓝篮子 front left (19) holding a 红圣女果 23 and a 白奶片 24; 白盒子 front right (20, empty); TWO 黄碗 at the back, left (21, empty) and right (22, empty). -->
<semantic_map frame="robot">
  <object id="1" name="圣女果" color="红色" shape="球体" x="0.300" y="0.240" z="0.6425" size="0.035"/>
  <object id="2" name="圣女果" color="黄色" shape="球体" x="0.300" y="0.120" z="0.6425" size="0.035"/>
  <object id="3" name="圣女果" color="红色" shape="球体" x="0.300" y="0.000" z="0.6425" size="0.035"/>
  <object id="4" name="圣女果" color="红色" shape="球体" x="0.300" y="-0.120" z="0.6425" size="0.035"/>
  <object id="5" name="圣女果" color="黄色" shape="球体" x="0.300" y="-0.240" z="0.6425" size="0.035"/>
  <object id="6" name="米饼" color="白色" shape="圆柱体" x="0.450" y="0.250" z="0.6700" size="0.090"/>
  <object id="7" name="米饼" color="白色" shape="圆柱体" x="0.450" y="0.120" z="0.6550" size="0.060"/>
  <object id="8" name="米饼" color="黄色" shape="圆柱体" x="0.450" y="-0.010" z="0.6550" size="0.060"/>
  <object id="9" name="水杯" color="蓝色" shape="圆柱体" x="0.450" y="-0.150" z="0.6750" size="0.100"/>
  <object id="10" name="水杯" color="绿色" shape="圆柱体" x="0.450" y="-0.290" z="0.6750" size="0.100"/>
  <object id="11" name="奶片" color="白色" shape="圆柱体" x="0.600" y="0.210" z="0.6400" size="0.030"/>
  <object id="12" name="奶片" color="白色" shape="圆柱体" x="0.600" y="0.080" z="0.6400" size="0.030"/>
  <object id="13" name="奶片" color="粉色" shape="圆柱体" x="0.600" y="-0.050" z="0.6400" size="0.030"/>
  <object id="14" name="围嘴" color="黄色" shape="其他" x="0.600" y="-0.200" z="0.7150" size="0.180"/>
  <object id="15" name="果泥" color="绿色" shape="长方体" x="0.740" y="0.120" z="0.6700" size="0.090"/>
  <object id="16" name="果泥" color="橙色" shape="长方体" x="0.740" y="-0.030" z="0.6700" size="0.090"/>
  <object id="17" name="橘子" color="橙色" shape="球体" x="0.740" y="-0.180" z="0.6600" size="0.070"/>
  <object id="18" name="橘子" color="绿色" shape="球体" x="0.740" y="-0.310" z="0.6600" size="0.070"/>
  <object id="19" name="篮子" color="蓝色" shape="长方体" x="0.320" y="0.520" z="0.6500" size="0.300"/>
  <object id="20" name="盒子" color="白色" shape="长方体" x="0.330" y="-0.530" z="0.6500" size="0.260"/>
  <object id="21" name="碗" color="黄色" shape="圆柱体" x="0.800" y="0.420" z="0.6500" size="0.240"/>
  <object id="22" name="碗" color="黄色" shape="圆柱体" x="0.800" y="-0.460" z="0.6500" size="0.240"/>
  <object id="23" name="圣女果" color="红色" shape="球体" x="0.300" y="0.490" z="0.6425" size="0.035"/>
  <object id="24" name="奶片" color="白色" shape="圆柱体" x="0.350" y="0.560" z="0.6400" size="0.030"/>
</semantic_map>
