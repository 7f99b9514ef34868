<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 35: 浴室置物架 (Chinese values). Front row 5 发圈 黑/黑/粉/黑/白 (one size); row 2 洗发水 大蓝 6 / 小蓝 7 / 小白 8, 润唇膏 红/粉; back row 浴球 大粉 11 / 小粉 12 / 小黄 13 (round), 黑梳子 (long). TWO BLUE 篮子 on the left, front (15) and back (16, holding a 黑发圈 19 and a 绿面膜 20); 粉盒子 front right (17) holding a 红润唇膏 21; 白桶 back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="发圈" color="黑色" shape="圆柱体" x="0.300" y="0.260" z="0.6450" size="0.040"/>
  <object id="2" name="发圈" color="黑色" shape="圆柱体" x="0.300" y="0.130" z="0.6450" size="0.040"/>
  <object id="3" name="发圈" color="粉色" shape="圆柱体" x="0.300" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="发圈" color="黑色" shape="圆柱体" x="0.300" y="-0.130" z="0.6450" size="0.040"/>
  <object id="5" name="发圈" color="白色" shape="圆柱体" x="0.300" y="-0.260" z="0.6450" size="0.040"/>
  <object id="6" name="洗发水" color="蓝色" shape="圆柱体" x="0.450" y="0.250" z="0.7250" size="0.200"/>
  <object id="7" name="洗发水" color="蓝色" shape="圆柱体" x="0.450" y="0.070" z="0.6950" size="0.140"/>
  <object id="8" name="洗发水" color="白色" shape="圆柱体" x="0.450" y="-0.090" z="0.6950" size="0.140"/>
  <object id="9" name="润唇膏" color="红色" shape="圆柱体" x="0.450" y="-0.220" z="0.6550" size="0.060"/>
  <object id="10" name="润唇膏" color="粉色" shape="圆柱体" x="0.450" y="-0.320" z="0.6550" size="0.060"/>
  <object id="11" name="浴球" color="粉色" shape="球体" x="0.610" y="0.200" z="0.6700" size="0.090"/>
  <object id="12" name="浴球" color="粉色" shape="球体" x="0.610" y="-0.010" z="0.6550" size="0.060"/>
  <object id="13" name="浴球" color="黄色" shape="球体" x="0.610" y="-0.120" z="0.6550" size="0.060"/>
  <object id="14" name="梳子" color="黑色" shape="长方体" x="0.610" y="-0.280" z="0.7050" size="0.160"/>
  <object id="15" name="篮子" color="蓝色" shape="长方体" x="0.340" y="0.500" z="0.6500" size="0.220"/>
  <object id="16" name="篮子" color="蓝色" shape="长方体" x="0.770" y="0.440" z="0.6500" size="0.220"/>
  <object id="17" name="盒子" color="粉色" shape="长方体" x="0.340" y="-0.500" z="0.6500" size="0.220"/>
  <object id="18" name="桶" color="白色" shape="圆柱体" x="0.780" y="-0.460" z="0.6500" size="0.200"/>
  <object id="19" name="发圈" color="黑色" shape="圆柱体" x="0.740" y="0.410" z="0.6450" size="0.040"/>
  <object id="20" name="面膜" color="绿色" shape="长方体" x="0.800" y="0.470" z="0.6650" size="0.080"/>
  <object id="21" name="润唇膏" color="红色" shape="圆柱体" x="0.340" y="-0.500" z="0.6550" size="0.060"/>
</semantic_map>
