<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 23: 洗衣房 (Chinese values). Front row of SIX 晾衣夹 红/蓝/红/黄/蓝/红; row 2 手套 大黄 7 / 小黄 8 / 小蓝 9, 黄海绵 10; row 3 袜子 白 11 / 黑 12 / 白 13, 绿海绵 14. 白桶 front right 15; TWO BLUE 篮子 at the back, right 16 (empty) and left 17 (a 白袜子 19 and a 红晾衣夹 20 inside); 红盒子 front left 18. -->
<semantic_map frame="robot">
  <object id="1" name="晾衣夹" color="红色" shape="box" x="0.300" y="0.275" z="0.6500" size="0.050"/>
  <object id="2" name="晾衣夹" color="蓝色" shape="box" x="0.300" y="0.165" z="0.6500" size="0.050"/>
  <object id="3" name="晾衣夹" color="红色" shape="box" x="0.300" y="0.055" z="0.6500" size="0.050"/>
  <object id="4" name="晾衣夹" color="黄色" shape="box" x="0.300" y="-0.055" z="0.6500" size="0.050"/>
  <object id="5" name="晾衣夹" color="蓝色" shape="box" x="0.300" y="-0.165" z="0.6500" size="0.050"/>
  <object id="6" name="晾衣夹" color="红色" shape="box" x="0.300" y="-0.275" z="0.6500" size="0.050"/>
  <object id="7" name="手套" color="黄色" shape="irregular" x="0.450" y="0.240" z="0.7250" size="0.200"/>
  <object id="8" name="手套" color="黄色" shape="irregular" x="0.450" y="0.060" z="0.6950" size="0.140"/>
  <object id="9" name="手套" color="蓝色" shape="irregular" x="0.450" y="-0.110" z="0.6950" size="0.140"/>
  <object id="10" name="海绵" color="黄色" shape="box" x="0.450" y="-0.270" z="0.6750" size="0.100"/>
  <object id="11" name="袜子" color="白色" shape="irregular" x="0.620" y="0.200" z="0.6800" size="0.110"/>
  <object id="12" name="袜子" color="黑色" shape="irregular" x="0.620" y="0.060" z="0.6800" size="0.110"/>
  <object id="13" name="袜子" color="白色" shape="irregular" x="0.620" y="-0.080" z="0.6800" size="0.110"/>
  <object id="14" name="海绵" color="绿色" shape="box" x="0.620" y="-0.220" z="0.6750" size="0.100"/>
  <object id="15" name="桶" color="白色" shape="cylinder" x="0.340" y="-0.560" z="0.6500" size="0.260"/>
  <object id="16" name="篮子" color="蓝色" shape="box" x="0.790" y="-0.430" z="0.6500" size="0.300"/>
  <object id="17" name="篮子" color="蓝色" shape="box" x="0.790" y="0.420" z="0.6500" size="0.300"/>
  <object id="18" name="盒子" color="红色" shape="box" x="0.350" y="0.570" z="0.6500" size="0.240"/>
  <object id="19" name="袜子" color="白色" shape="irregular" x="0.780" y="0.440" z="0.6800" size="0.110"/>
  <object id="20" name="晾衣夹" color="红色" shape="box" x="0.810" y="0.390" z="0.6500" size="0.050"/>
</semantic_map>
