<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 16: 电器维修台 (Chinese values): front row of 4 电容 (蓝, 黑, 蓝, 蓝; one size); row 2 遥控器 big black 5 / small black 6 / small white 7, green 芯片; row 3 数据线 白/黑/白; back 万用表, 烙铁. 黑盒子 (left, a green 芯片 18 inside), 黄盒子 (right), 灰桶 (back, a blue 电容 17 inside). -->
<semantic_map frame="robot">
  <object id="1" name="电容" color="蓝色" shape="圆柱形" x="0.300" y="0.210" z="0.6450" size="0.040"/>
  <object id="2" name="电容" color="黑色" shape="圆柱形" x="0.300" y="0.070" z="0.6450" size="0.040"/>
  <object id="3" name="电容" color="蓝色" shape="圆柱形" x="0.300" y="-0.070" z="0.6450" size="0.040"/>
  <object id="4" name="电容" color="蓝色" shape="圆柱形" x="0.300" y="-0.210" z="0.6450" size="0.040"/>
  <object id="5" name="遥控器" color="黑色" shape="长方体" x="0.450" y="0.230" z="0.7150" size="0.180"/>
  <object id="6" name="遥控器" color="黑色" shape="长方体" x="0.450" y="0.060" z="0.6850" size="0.120"/>
  <object id="7" name="遥控器" color="白色" shape="长方体" x="0.450" y="-0.090" z="0.6850" size="0.120"/>
  <object id="8" name="芯片" color="绿色" shape="长方体" x="0.450" y="-0.230" z="0.6450" size="0.040"/>
  <object id="9" name="数据线" color="白色" shape="圆柱形" x="0.600" y="0.180" z="0.7000" size="0.150"/>
  <object id="10" name="数据线" color="黑色" shape="圆柱形" x="0.600" y="0.010" z="0.7000" size="0.150"/>
  <object id="11" name="数据线" color="白色" shape="圆柱形" x="0.600" y="-0.160" z="0.7000" size="0.150"/>
  <object id="12" name="万用表" color="黄色" shape="长方体" x="0.740" y="0.200" z="0.6950" size="0.140"/>
  <object id="13" name="烙铁" color="红色" shape="圆柱形" x="0.730" y="-0.280" z="0.7250" size="0.200"/>
  <object id="14" name="盒子" color="黑色" shape="长方体" x="0.400" y="0.480" z="0.6500" size="0.260"/>
  <object id="15" name="盒子" color="黄色" shape="长方体" x="0.400" y="-0.480" z="0.6500" size="0.260"/>
  <object id="16" name="桶" color="灰色" shape="圆柱形" x="0.820" y="-0.020" z="0.6500" size="0.240"/>
  <object id="17" name="电容" color="蓝色" shape="圆柱形" x="0.810" y="0.010" z="0.6450" size="0.040"/>
  <object id="18" name="芯片" color="绿色" shape="长方体" x="0.390" y="0.470" z="0.6450" size="0.040"/>
</semantic_map>
