<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 31: 化学实验台 (Chinese values). Front row 5 试剂瓶 棕/白/棕/棕/白; row 2 锥形瓶 大白 6 / 小白 7 / 小蓝 8, 银药匙 9; row 3 培养皿 白/白/黄, 红温度计. TWO BLUE 托盘 on the left at the same y, front (14) and back (15); 黄桶 front right (16) holding a 棕试剂瓶 18 and a 白培养皿 19; 白盒子 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="试剂瓶" color="棕色" shape="圆柱体" x="0.300" y="0.250" z="0.6650" size="0.080"/>
  <object id="2" name="试剂瓶" color="白色" shape="圆柱体" x="0.300" y="0.125" z="0.6650" size="0.080"/>
  <object id="3" name="试剂瓶" color="棕色" shape="圆柱体" x="0.300" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="试剂瓶" color="棕色" shape="圆柱体" x="0.300" y="-0.125" z="0.6650" size="0.080"/>
  <object id="5" name="试剂瓶" color="白色" shape="圆柱体" x="0.300" y="-0.250" z="0.6650" size="0.080"/>
  <object id="6" name="锥形瓶" color="白色" shape="圆锥体" x="0.450" y="0.220" z="0.7050" size="0.160"/>
  <object id="7" name="锥形瓶" color="白色" shape="圆锥体" x="0.450" y="0.070" z="0.6750" size="0.100"/>
  <object id="8" name="锥形瓶" color="蓝色" shape="圆锥体" x="0.450" y="-0.080" z="0.6750" size="0.100"/>
  <object id="9" name="药匙" color="银色" shape="长方体" x="0.450" y="-0.230" z="0.6850" size="0.120"/>
  <object id="10" name="培养皿" color="白色" shape="圆柱体" x="0.600" y="0.200" z="0.6700" size="0.090"/>
  <object id="11" name="培养皿" color="白色" shape="圆柱体" x="0.600" y="0.070" z="0.6700" size="0.090"/>
  <object id="12" name="培养皿" color="黄色" shape="圆柱体" x="0.600" y="-0.060" z="0.6700" size="0.090"/>
  <object id="13" name="温度计" color="红色" shape="圆柱体" x="0.600" y="-0.220" z="0.7250" size="0.200"/>
  <object id="14" name="托盘" color="蓝色" shape="长方体" x="0.350" y="0.550" z="0.6500" size="0.260"/>
  <object id="15" name="托盘" color="蓝色" shape="长方体" x="0.750" y="0.550" z="0.6500" size="0.260"/>
  <object id="16" name="桶" color="黄色" shape="圆柱体" x="0.340" y="-0.550" z="0.6500" size="0.240"/>
  <object id="17" name="盒子" color="白色" shape="长方体" x="0.760" y="-0.460" z="0.6500" size="0.260"/>
  <object id="18" name="试剂瓶" color="棕色" shape="圆柱体" x="0.320" y="-0.530" z="0.6650" size="0.080"/>
  <object id="19" name="培养皿" color="白色" shape="圆柱体" x="0.370" y="-0.570" z="0.6700" size="0.090"/>
</semantic_map>
