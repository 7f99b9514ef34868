<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 39: 回收分类站 (Chinese values). Front row 易拉罐 红1/银2/红3/蓝4 (one size, even row); row 2 塑料瓶 大绿5/小绿6/小白7 + 蓝瓶盖8; row 3 电池 黄9/黄10/黑11 + 白灯泡12 + 灰报纸13; 棕玻璃瓶 14 behind the black 电池. TWO BLUE 垃圾桶 on the left at the same y, front (15, holding a 银易拉罐 19) and back (16, holding a 小绿塑料瓶 21); 黄盒子 front right (17, holding a 黑电池 20); 红垃圾桶 back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="易拉罐" color="红色" shape="圆柱形" x="0.300" y="0.235" z="0.6750" size="0.100"/>
  <object id="2" name="易拉罐" color="银色" shape="圆柱形" x="0.300" y="0.095" z="0.6750" size="0.100"/>
  <object id="3" name="易拉罐" color="红色" shape="圆柱形" x="0.300" y="-0.045" z="0.6750" size="0.100"/>
  <object id="4" name="易拉罐" color="蓝色" shape="圆柱形" x="0.300" y="-0.185" z="0.6750" size="0.100"/>
  <object id="5" name="塑料瓶" color="绿色" shape="圆柱形" x="0.460" y="0.240" z="0.7350" size="0.220"/>
  <object id="6" name="塑料瓶" color="绿色" shape="圆柱形" x="0.460" y="0.070" z="0.6950" size="0.140"/>
  <object id="7" name="塑料瓶" color="白色" shape="圆柱形" x="0.460" y="-0.080" z="0.6950" size="0.140"/>
  <object id="8" name="瓶盖" color="蓝色" shape="圆柱形" x="0.460" y="-0.225" z="0.6450" size="0.040"/>
  <object id="9" name="电池" color="黄色" shape="圆柱形" x="0.620" y="0.225" z="0.6500" size="0.050"/>
  <object id="10" name="电池" color="黄色" shape="圆柱形" x="0.620" y="0.105" z="0.6500" size="0.050"/>
  <object id="11" name="电池" color="黑色" shape="圆柱形" x="0.620" y="-0.015" z="0.6500" size="0.050"/>
  <object id="12" name="灯泡" color="白色" shape="球形" x="0.620" y="-0.140" z="0.6650" size="0.080"/>
  <object id="13" name="报纸" color="灰色" shape="长方体" x="0.620" y="-0.290" z="0.7450" size="0.240"/>
  <object id="14" name="玻璃瓶" color="棕色" shape="圆柱形" x="0.700" y="-0.015" z="0.6750" size="0.100"/>
  <object id="15" name="垃圾桶" color="蓝色" shape="圆柱形" x="0.335" y="0.510" z="0.6500" size="0.260"/>
  <object id="16" name="垃圾桶" color="蓝色" shape="圆柱形" x="0.760" y="0.510" z="0.6500" size="0.260"/>
  <object id="17" name="盒子" color="黄色" shape="长方体" x="0.328" y="-0.497" z="0.6500" size="0.220"/>
  <object id="18" name="垃圾桶" color="红色" shape="圆柱形" x="0.775" y="-0.420" z="0.6500" size="0.260"/>
  <object id="19" name="易拉罐" color="银色" shape="圆柱形" x="0.345" y="0.520" z="0.6750" size="0.100"/>
  <object id="20" name="电池" color="黑色" shape="圆柱形" x="0.342" y="-0.485" z="0.6500" size="0.050"/>
  <object id="21" name="塑料瓶" color="绿色" shape="圆柱形" x="0.750" y="0.500" z="0.6950" size="0.140"/>
</semantic_map>
