<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 28: 五金行柜台 (Chinese values, 14 loose). Front row 5 螺帽 银/银/黑/银/黑 (middle 银 = 2, middle of the row = 3); row 2 华司 大银 6 / 小银 7 / 小黑 8, 黄胶带 9; row 3 银铁钉 10, 11, 弹簧 大红 12 / 小红 13; 白挂勾 14 at the back. TWO BLUE 盒子 front left (15) and front right (16); 白托盘 back left (17) holding a 银螺帽 19 and a 银铁钉 20; 红桶 back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="螺帽" color="银色" shape="圆柱体" x="0.295" y="0.240" z="0.6475" size="0.045"/>
  <object id="2" name="螺帽" color="银色" shape="圆柱体" x="0.295" y="0.120" z="0.6475" size="0.045"/>
  <object id="3" name="螺帽" color="黑色" shape="圆柱体" x="0.295" y="0.000" z="0.6475" size="0.045"/>
  <object id="4" name="螺帽" color="银色" shape="圆柱体" x="0.295" y="-0.120" z="0.6475" size="0.045"/>
  <object id="5" name="螺帽" color="黑色" shape="圆柱体" x="0.295" y="-0.240" z="0.6475" size="0.045"/>
  <object id="6" name="华司" color="银色" shape="圆柱体" x="0.430" y="0.220" z="0.6600" size="0.070"/>
  <object id="7" name="华司" color="银色" shape="圆柱体" x="0.430" y="0.090" z="0.6450" size="0.040"/>
  <object id="8" name="华司" color="黑色" shape="圆柱体" x="0.430" y="-0.040" z="0.6450" size="0.040"/>
  <object id="9" name="胶带" color="黄色" shape="圆柱体" x="0.430" y="-0.190" z="0.6800" size="0.110"/>
  <object id="10" name="铁钉" color="银色" shape="圆柱体" x="0.565" y="0.200" z="0.6600" size="0.070"/>
  <object id="11" name="铁钉" color="银色" shape="圆柱体" x="0.565" y="0.060" z="0.6600" size="0.070"/>
  <object id="12" name="弹簧" color="红色" shape="圆柱体" x="0.565" y="-0.080" z="0.6700" size="0.090"/>
  <object id="13" name="弹簧" color="红色" shape="圆柱体" x="0.565" y="-0.220" z="0.6525" size="0.055"/>
  <object id="14" name="挂勾" color="白色" shape="长方体" x="0.690" y="-0.020" z="0.6650" size="0.080"/>
  <object id="15" name="盒子" color="蓝色" shape="长方体" x="0.335" y="0.545" z="0.6500" size="0.250"/>
  <object id="16" name="盒子" color="蓝色" shape="长方体" x="0.335" y="-0.545" z="0.6500" size="0.250"/>
  <object id="17" name="托盘" color="白色" shape="长方体" x="0.780" y="0.380" z="0.6500" size="0.280"/>
  <object id="18" name="桶" color="红色" shape="圆柱体" x="0.785" y="-0.390" z="0.6500" size="0.240"/>
  <object id="19" name="螺帽" color="银色" shape="圆柱体" x="0.760" y="0.360" z="0.6475" size="0.045"/>
  <object id="20" name="铁钉" color="银色" shape="圆柱体" x="0.800" y="0.410" z="0.6600" size="0.070"/>
</semantic_map>
