<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 17: 野餐垫: 前排饭团 白/白/白/黑; 二排三明治 大/小 + 蓝便当; 三排水壶 蓝/红 + 纸杯 白×2; 蓝色盒子左右各一, 灰色垃圾桶在后面(里面有白纸巾) -->
<semantic_map frame="robot">
  <object id="1" name="饭团" color="白色" shape="球形" x="0.320" y="0.220" z="0.6650" size="0.080"/>
  <object id="2" name="饭团" color="白色" shape="球形" x="0.320" y="0.100" z="0.6650" size="0.080"/>
  <object id="3" name="饭团" color="白色" shape="球形" x="0.320" y="-0.020" z="0.6650" size="0.080"/>
  <object id="4" name="饭团" color="黑色" shape="球形" x="0.320" y="-0.140" z="0.6650" size="0.080"/>
  <object id="5" name="三明治" color="白色" shape="箱形" x="0.480" y="0.200" z="0.6950" size="0.140"/>
  <object id="6" name="三明治" color="白色" shape="箱形" x="0.480" y="0.040" z="0.6700" size="0.090"/>
  <object id="7" name="便当" color="蓝色" shape="箱形" x="0.480" y="-0.140" z="0.7150" size="0.180"/>
  <object id="8" name="水壶" color="蓝色" shape="圆柱" x="0.660" y="0.180" z="0.7000" size="0.150"/>
  <object id="9" name="水壶" color="红色" shape="圆柱" x="0.660" y="0.000" z="0.7000" size="0.150"/>
  <object id="10" name="纸杯" color="白色" shape="圆柱" x="0.660" y="-0.160" z="0.6650" size="0.080"/>
  <object id="11" name="纸杯" color="白色" shape="圆柱" x="0.660" y="-0.280" z="0.6650" size="0.080"/>
  <object id="12" name="盒子" color="蓝色" shape="箱形" x="0.380" y="0.540" z="0.6500" size="0.260"/>
  <object id="13" name="盒子" color="蓝色" shape="箱形" x="0.380" y="-0.540" z="0.6500" size="0.260"/>
  <object id="14" name="垃圾桶" color="灰色" shape="圆柱" x="0.880" y="0.020" z="0.6500" size="0.240"/>
  <object id="15" name="纸巾" color="白色" shape="箱形" x="0.870" y="0.040" z="0.6750" size="0.100"/>
</semantic_map>
