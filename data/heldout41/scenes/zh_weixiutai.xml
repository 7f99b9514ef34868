<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 41: 电子维修台 (Chinese values). Front row 4 电阻 棕/蓝/棕/棕 (one size, even); row 2 电路板 大绿 5 / 小绿 6 / 小蓝 7, 插头 白 8 / 黑 9; row 3 灰排线 10, 银焊锡 11, 蓝吸锡器 12, 开关 黑 13 / 红 14. TWO 灰托盘 on the left, front (15, holding a 蓝电阻 19 and a 黑开关 20) and back (16, empty), same y; 黑盒子 front right (17, empty); 红桶 back right (18) holding a 小绿电路板 21. -->
<semantic_map frame="robot">
  <object id="1" name="电阻" color="棕色" shape="圆柱体" x="0.310" y="0.225" z="0.6400" size="0.030"/>
  <object id="2" name="电阻" color="蓝色" shape="圆柱体" x="0.310" y="0.075" z="0.6400" size="0.030"/>
  <object id="3" name="电阻" color="棕色" shape="圆柱体" x="0.310" y="-0.075" z="0.6400" size="0.030"/>
  <object id="4" name="电阻" color="棕色" shape="圆柱体" x="0.310" y="-0.225" z="0.6400" size="0.030"/>
  <object id="5" name="电路板" color="绿色" shape="长方体" x="0.460" y="0.250" z="0.7050" size="0.160"/>
  <object id="6" name="电路板" color="绿色" shape="长方体" x="0.460" y="0.090" z="0.6750" size="0.100"/>
  <object id="7" name="电路板" color="蓝色" shape="长方体" x="0.460" y="-0.060" z="0.6750" size="0.100"/>
  <object id="8" name="插头" color="白色" shape="长方体" x="0.460" y="-0.200" z="0.6550" size="0.060"/>
  <object id="9" name="插头" color="黑色" shape="长方体" x="0.460" y="-0.320" z="0.6550" size="0.060"/>
  <object id="10" name="排线" color="灰色" shape="其他" x="0.610" y="0.230" z="0.6850" size="0.120"/>
  <object id="11" name="焊锡" color="银色" shape="圆柱体" x="0.610" y="0.090" z="0.6550" size="0.060"/>
  <object id="12" name="吸锡器" color="蓝色" shape="圆柱体" x="0.610" y="-0.060" z="0.7150" size="0.180"/>
  <object id="13" name="开关" color="黑色" shape="长方体" x="0.610" y="-0.200" z="0.6450" size="0.040"/>
  <object id="14" name="开关" color="红色" shape="长方体" x="0.610" y="-0.310" z="0.6450" size="0.040"/>
  <object id="15" name="托盘" color="灰色" shape="长方体" x="0.330" y="0.510" z="0.6500" size="0.300"/>
  <object id="16" name="托盘" color="灰色" shape="长方体" x="0.780" y="0.510" z="0.6500" size="0.300"/>
  <object id="17" name="盒子" color="黑色" shape="长方体" x="0.340" y="-0.530" z="0.6500" size="0.260"/>
  <object id="18" name="桶" color="红色" shape="圆柱体" x="0.780" y="-0.470" z="0.6500" size="0.260"/>
  <object id="19" name="电阻" color="蓝色" shape="圆柱体" x="0.300" y="0.480" z="0.6400" size="0.030"/>
  <object id="20" name="开关" color="黑色" shape="长方体" x="0.370" y="0.540" z="0.6450" size="0.040"/>
  <object id="21" name="电路板" color="绿色" shape="长方体" x="0.770" y="-0.460" z="0.6750" size="0.100"/>
</semantic_map>
