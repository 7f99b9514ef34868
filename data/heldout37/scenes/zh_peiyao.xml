<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 37: 药房配药台 (Chinese values). Front row 5 口服液 棕/棕/白/棕/白; row 2 冲剂 大黄 6 / 小黄 7 / 小绿 8, 白量杯 9; row 3 白棉球 10, 11, 灰血压计 12, 棕膏药 13; back row 药片 粉 14 / 蓝 15. 绿盒子 front left (16) holding a 白棉球 20 and a 棕口服液 21; 黄桶 front right (17); TWO BLUE 篮子 at the back, left (18) and right (19, holding a 粉药片 22). -->
<semantic_map frame="robot">
  <object id="1" name="口服液" color="棕色" shape="圆柱体" x="0.300" y="0.260" z="0.6550" size="0.060"/>
  <object id="2" name="口服液" color="棕色" shape="圆柱体" x="0.300" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="口服液" color="白色" shape="圆柱体" x="0.300" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="口服液" color="棕色" shape="圆柱体" x="0.300" y="-0.130" z="0.6550" size="0.060"/>
  <object id="5" name="口服液" color="白色" shape="圆柱体" x="0.300" y="-0.260" z="0.6550" size="0.060"/>
  <object id="6" name="冲剂" color="黄色" shape="长方体" x="0.450" y="0.240" z="0.6850" size="0.120"/>
  <object id="7" name="冲剂" color="黄色" shape="长方体" x="0.450" y="0.090" z="0.6650" size="0.080"/>
  <object id="8" name="冲剂" color="绿色" shape="长方体" x="0.450" y="-0.060" z="0.6650" size="0.080"/>
  <object id="9" name="量杯" color="白色" shape="圆柱体" x="0.450" y="-0.220" z="0.6600" size="0.070"/>
  <object id="10" name="棉球" color="白色" shape="球体" x="0.600" y="0.240" z="0.6500" size="0.050"/>
  <object id="11" name="棉球" color="白色" shape="球体" x="0.600" y="0.120" z="0.6500" size="0.050"/>
  <object id="12" name="血压计" color="灰色" shape="长方体" x="0.600" y="-0.040" z="0.7250" size="0.200"/>
  <object id="13" name="膏药" color="棕色" shape="长方体" x="0.600" y="-0.230" z="0.6750" size="0.100"/>
  <object id="14" name="药片" color="粉色" shape="长方体" x="0.740" y="0.080" z="0.6550" size="0.060"/>
  <object id="15" name="药片" color="蓝色" shape="长方体" x="0.740" y="-0.060" z="0.6550" size="0.060"/>
  <object id="16" name="盒子" color="绿色" shape="长方体" x="0.330" y="0.530" z="0.6500" size="0.240"/>
  <object id="17" name="桶" color="黄色" shape="圆柱体" x="0.350" y="-0.540" z="0.6500" size="0.240"/>
  <object id="18" name="篮子" color="蓝色" shape="长方体" x="0.780" y="0.430" z="0.6500" size="0.280"/>
  <object id="19" name="篮子" color="蓝色" shape="长方体" x="0.780" y="-0.430" z="0.6500" size="0.280"/>
  <object id="20" name="棉球" color="白色" shape="球体" x="0.310" y="0.500" z="0.6500" size="0.050"/>
  <object id="21" name="口服液" color="棕色" shape="圆柱体" x="0.360" y="0.570" z="0.6550" size="0.060"/>
  <object id="22" name="药片" color="粉色" shape="长方体" x="0.780" y="-0.430" z="0.6550" size="0.060"/>
</semantic_map>
