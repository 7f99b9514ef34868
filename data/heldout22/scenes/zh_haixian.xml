<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 22: 海鲜摊 (Chinese values, 14 loose). 前排蛤蜊 白/棕/棕/白/白 (一样大); 第二排草虾 大灰 6 / 小灰 7 / 小红 8, 扇贝 白 9 / 橙 10; 第三排柠檬 黄 11 / 绿 12, 白花枝 13, 红螃蟹 14. 两个白色盒子在前面, 左 (15) 右 (16); 红色的桶 左后 (17), 里面有一只灰色小草虾 19 和一个白蛤蜊 20; 蓝色的碗 右后 (18). -->
<semantic_map frame="robot">
  <object id="1" name="蛤蜊" color="白色" shape="球体" x="0.305" y="0.245" z="0.6500" size="0.050"/>
  <object id="2" name="蛤蜊" color="棕色" shape="球体" x="0.305" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="蛤蜊" color="棕色" shape="球体" x="0.305" y="-0.005" z="0.6500" size="0.050"/>
  <object id="4" name="蛤蜊" color="白色" shape="球体" x="0.305" y="-0.130" z="0.6500" size="0.050"/>
  <object id="5" name="蛤蜊" color="白色" shape="球体" x="0.305" y="-0.255" z="0.6500" size="0.050"/>
  <object id="6" name="草虾" color="灰色" shape="圆柱体" x="0.455" y="0.250" z="0.6800" size="0.110"/>
  <object id="7" name="草虾" color="灰色" shape="圆柱体" x="0.455" y="0.115" z="0.6600" size="0.070"/>
  <object id="8" name="草虾" color="红色" shape="圆柱体" x="0.455" y="-0.020" z="0.6600" size="0.070"/>
  <object id="9" name="扇贝" color="白色" shape="球体" x="0.455" y="-0.160" z="0.6700" size="0.090"/>
  <object id="10" name="扇贝" color="橙色" shape="球体" x="0.455" y="-0.295" z="0.6700" size="0.090"/>
  <object id="11" name="柠檬" color="黄色" shape="楔形" x="0.615" y="0.200" z="0.6500" size="0.050"/>
  <object id="12" name="柠檬" color="绿色" shape="楔形" x="0.615" y="0.080" z="0.6500" size="0.050"/>
  <object id="13" name="花枝" color="白色" shape="长方体" x="0.615" y="-0.070" z="0.7250" size="0.200"/>
  <object id="14" name="螃蟹" color="红色" shape="长方体" x="0.615" y="-0.250" z="0.7050" size="0.160"/>
  <object id="15" name="盒子" color="白色" shape="长方体" x="0.340" y="0.590" z="0.6500" size="0.260"/>
  <object id="16" name="盒子" color="白色" shape="长方体" x="0.345" y="-0.590" z="0.6500" size="0.260"/>
  <object id="17" name="桶" color="红色" shape="圆柱体" x="0.790" y="0.400" z="0.6500" size="0.260"/>
  <object id="18" name="碗" color="蓝色" shape="圆柱体" x="0.800" y="-0.380" z="0.6500" size="0.220"/>
  <object id="19" name="草虾" color="灰色" shape="圆柱体" x="0.770" y="0.430" z="0.6600" size="0.070"/>
  <object id="20" name="蛤蜊" color="白色" shape="球体" x="0.815" y="0.375" z="0.6500" size="0.050"/>
</semantic_map>
