<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 14: 儿童美术桌: 前排水彩笔 红/黄/红/蓝 (一样大); 第二排橡皮泥 红大/红小/绿小, 胶水瓶 白/黄; 第三排粉贴纸本, 亮片瓶 金/银, 紫扭扭棒. 黄篮子(左), 红碗(右), 黄盒子(后, 里面有红水彩笔 17 和绿色小橡皮泥 18). -->
<semantic_map frame="robot">
  <object id="1" name="水彩笔" color="红色" shape="圆柱" x="0.300" y="0.240" z="0.6900" size="0.130"/>
  <object id="2" name="水彩笔" color="黄色" shape="圆柱" x="0.300" y="0.110" z="0.6900" size="0.130"/>
  <object id="3" name="水彩笔" color="红色" shape="圆柱" x="0.300" y="-0.020" z="0.6900" size="0.130"/>
  <object id="4" name="水彩笔" color="蓝色" shape="圆柱" x="0.300" y="-0.150" z="0.6900" size="0.130"/>
  <object id="5" name="橡皮泥" color="红色" shape="圆柱" x="0.450" y="0.260" z="0.6700" size="0.090"/>
  <object id="6" name="橡皮泥" color="红色" shape="圆柱" x="0.450" y="0.140" z="0.6550" size="0.060"/>
  <object id="7" name="橡皮泥" color="绿色" shape="圆柱" x="0.450" y="0.020" z="0.6550" size="0.060"/>
  <object id="8" name="胶水瓶" color="白色" shape="圆柱" x="0.450" y="-0.110" z="0.6750" size="0.100"/>
  <object id="9" name="胶水瓶" color="黄色" shape="圆柱" x="0.450" y="-0.240" z="0.6750" size="0.100"/>
  <object id="10" name="贴纸本" color="粉色" shape="方形" x="0.600" y="0.220" z="0.7000" size="0.150"/>
  <object id="11" name="亮片瓶" color="金色" shape="圆柱" x="0.600" y="0.070" z="0.6650" size="0.080"/>
  <object id="12" name="亮片瓶" color="银色" shape="圆柱" x="0.600" y="-0.070" z="0.6650" size="0.080"/>
  <object id="13" name="扭扭棒" color="紫色" shape="圆柱" x="0.600" y="-0.220" z="0.6950" size="0.140"/>
  <object id="14" name="篮子" color="黄色" shape="方形" x="0.320" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="碗" color="红色" shape="圆柱" x="0.320" y="-0.540" z="0.6500" size="0.220"/>
  <object id="16" name="盒子" color="黄色" shape="方形" x="0.800" y="0.050" z="0.6500" size="0.260"/>
  <object id="17" name="水彩笔" color="红色" shape="圆柱" x="0.790" y="0.080" z="0.6900" size="0.130"/>
  <object id="18" name="橡皮泥" color="绿色" shape="圆柱" x="0.810" y="0.000" z="0.6550" size="0.060"/>
</semantic_map>
