<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 39: 文具店柜台 (Chinese values). Front row 钢笔 黑1/蓝2/红3/黑4/黑5 (one size); row 2 计算器 大黑6/小黑7/小白8 + 银圆规9; row 3 荧光笔 黄10/绿11/黄12 + 白修正液13 + 红印泥14; 蓝墨水 15 behind the green 荧光笔. 红盒子 front left (16, holding a 黑钢笔 20); 绿篮子 front right (17); TWO GREY 托盘 at the back, left (18, holding a 白修正液 21) and right (19, holding a 黄荧光笔 22). -->
<semantic_map frame="robot">
  <object id="1" name="钢笔" color="黑色" shape="圆柱形" x="0.290" y="0.260" z="0.6950" size="0.140"/>
  <object id="2" name="钢笔" color="蓝色" shape="圆柱形" x="0.290" y="0.130" z="0.6950" size="0.140"/>
  <object id="3" name="钢笔" color="红色" shape="圆柱形" x="0.290" y="0.000" z="0.6950" size="0.140"/>
  <object id="4" name="钢笔" color="黑色" shape="圆柱形" x="0.290" y="-0.130" z="0.6950" size="0.140"/>
  <object id="5" name="钢笔" color="黑色" shape="圆柱形" x="0.290" y="-0.260" z="0.6950" size="0.140"/>
  <object id="6" name="计算器" color="黑色" shape="长方体" x="0.450" y="0.240" z="0.7150" size="0.180"/>
  <object id="7" name="计算器" color="黑色" shape="长方体" x="0.450" y="0.065" z="0.6800" size="0.110"/>
  <object id="8" name="计算器" color="白色" shape="长方体" x="0.450" y="-0.085" z="0.6800" size="0.110"/>
  <object id="9" name="圆规" color="银色" shape="长方体" x="0.450" y="-0.240" z="0.6950" size="0.140"/>
  <object id="10" name="荧光笔" color="黄色" shape="圆柱形" x="0.610" y="0.225" z="0.6800" size="0.110"/>
  <object id="11" name="荧光笔" color="绿色" shape="圆柱形" x="0.610" y="0.095" z="0.6800" size="0.110"/>
  <object id="12" name="荧光笔" color="黄色" shape="圆柱形" x="0.610" y="-0.035" z="0.6800" size="0.110"/>
  <object id="13" name="修正液" color="白色" shape="圆柱形" x="0.610" y="-0.165" z="0.6700" size="0.090"/>
  <object id="14" name="印泥" color="红色" shape="圆柱形" x="0.610" y="-0.295" z="0.6650" size="0.080"/>
  <object id="15" name="墨水" color="蓝色" shape="圆柱形" x="0.700" y="0.095" z="0.6650" size="0.080"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.345" y="0.505" z="0.6500" size="0.240"/>
  <object id="17" name="篮子" color="绿色" shape="长方体" x="0.355" y="-0.515" z="0.6500" size="0.260"/>
  <object id="18" name="托盘" color="灰色" shape="长方体" x="0.780" y="0.345" z="0.6500" size="0.280"/>
  <object id="19" name="托盘" color="灰色" shape="长方体" x="0.785" y="-0.355" z="0.6500" size="0.280"/>
  <object id="20" name="钢笔" color="黑色" shape="圆柱形" x="0.355" y="0.495" z="0.6950" size="0.140"/>
  <object id="21" name="修正液" color="白色" shape="圆柱形" x="0.795" y="0.365" z="0.6700" size="0.090"/>
  <object id="22" name="荧光笔" color="黄色" shape="圆柱形" x="0.770" y="-0.340" z="0.6800" size="0.110"/>
</semantic_map>
