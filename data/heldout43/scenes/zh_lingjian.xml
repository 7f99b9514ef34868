<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 43: 单车零件 (Chinese values, bare colour form). Front row 4 链扣 金/金/银/金 (even; middle 金 = 2); row 2 脚踏 大黑 5 / 小黑 6 / 小红 7, 白车灯 8; row 3 把套 红 9 / 蓝 10, 反光片 红 11 / 黄 12; back: 白头盔 13. TWO GREEN 篮子 on the left, front (14) and back (15); 红碗 front right (16) holding a 红反光片 18 and a small 黑脚踏 19; 白盒子 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="链扣" color="金" shape="长方体" x="0.300" y="0.225" z="0.6450" size="0.040"/>
  <object id="2" name="链扣" color="金" shape="长方体" x="0.300" y="0.075" z="0.6450" size="0.040"/>
  <object id="3" name="链扣" color="银" shape="长方体" x="0.300" y="-0.075" z="0.6450" size="0.040"/>
  <object id="4" name="链扣" color="金" shape="长方体" x="0.300" y="-0.225" z="0.6450" size="0.040"/>
  <object id="5" name="脚踏" color="黑" shape="长方体" x="0.460" y="0.230" z="0.6850" size="0.120"/>
  <object id="6" name="脚踏" color="黑" shape="长方体" x="0.460" y="0.080" z="0.6650" size="0.080"/>
  <object id="7" name="脚踏" color="红" shape="长方体" x="0.460" y="-0.070" z="0.6650" size="0.080"/>
  <object id="8" name="车灯" color="白" shape="圆柱体" x="0.460" y="-0.210" z="0.6600" size="0.070"/>
  <object id="9" name="把套" color="红" shape="圆柱体" x="0.620" y="0.190" z="0.6850" size="0.120"/>
  <object id="10" name="把套" color="蓝" shape="圆柱体" x="0.620" y="0.040" z="0.6850" size="0.120"/>
  <object id="11" name="反光片" color="红" shape="长方体" x="0.620" y="-0.100" z="0.6550" size="0.060"/>
  <object id="12" name="反光片" color="黄" shape="长方体" x="0.620" y="-0.230" z="0.6550" size="0.060"/>
  <object id="13" name="头盔" color="白" shape="球体" x="0.800" y="-0.030" z="0.7450" size="0.240"/>
  <object id="14" name="篮子" color="绿" shape="长方体" x="0.340" y="0.540" z="0.6500" size="0.260"/>
  <object id="15" name="篮子" color="绿" shape="长方体" x="0.760" y="0.470" z="0.6500" size="0.260"/>
  <object id="16" name="碗" color="红" shape="圆柱体" x="0.360" y="-0.530" z="0.6500" size="0.220"/>
  <object id="17" name="盒子" color="白" shape="长方体" x="0.790" y="-0.430" z="0.6500" size="0.260"/>
  <object id="18" name="反光片" color="红" shape="长方体" x="0.340" y="-0.510" z="0.6550" size="0.060"/>
  <object id="19" name="脚踏" color="黑" shape="长方体" x="0.390" y="-0.560" z="0.6650" size="0.080"/>
</semantic_map>
