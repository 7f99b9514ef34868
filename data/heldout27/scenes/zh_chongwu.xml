<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 27: 宠物店柜台 (Chinese values). Front row 4 铃铛 黄/银/黄/黄 (even); row 2 项圈 大红 5 / 小红 6 / 小蓝 7, 绿逗猫棒; row 3 罐头 银/银, 白咬胶, 黄鱼食. THREE 篮子: TWO GREEN front left (13) and front right (14), yellow at the back (15); 灰桶 back right (16) holding a 黄铃铛 17 and a 白咬胶 18. -->
<semantic_map frame="robot">
  <object id="1" name="铃铛" color="黄色" shape="球体" x="0.300" y="0.270" z="0.6450" size="0.040"/>
  <object id="2" name="铃铛" color="银色" shape="球体" x="0.300" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="铃铛" color="黄色" shape="球体" x="0.300" y="-0.030" z="0.6450" size="0.040"/>
  <object id="4" name="铃铛" color="黄色" shape="球体" x="0.300" y="-0.180" z="0.6450" size="0.040"/>
  <object id="5" name="项圈" color="红色" shape="圆环" x="0.450" y="0.260" z="0.7050" size="0.160"/>
  <object id="6" name="项圈" color="红色" shape="圆环" x="0.450" y="0.100" z="0.6750" size="0.100"/>
  <object id="7" name="项圈" color="蓝色" shape="圆环" x="0.450" y="-0.050" z="0.6750" size="0.100"/>
  <object id="8" name="逗猫棒" color="绿色" shape="长条" x="0.450" y="-0.210" z="0.7350" size="0.220"/>
  <object id="9" name="罐头" color="银色" shape="圆柱体" x="0.610" y="0.220" z="0.6650" size="0.080"/>
  <object id="10" name="罐头" color="银色" shape="圆柱体" x="0.610" y="0.080" z="0.6650" size="0.080"/>
  <object id="11" name="咬胶" color="白色" shape="长方体" x="0.610" y="-0.060" z="0.6750" size="0.100"/>
  <object id="12" name="鱼食" color="黄色" shape="圆柱体" x="0.610" y="-0.200" z="0.6700" size="0.090"/>
  <object id="13" name="篮子" color="绿色" shape="长方体" x="0.340" y="0.530" z="0.6500" size="0.280"/>
  <object id="14" name="篮子" color="绿色" shape="长方体" x="0.350" y="-0.520" z="0.6500" size="0.280"/>
  <object id="15" name="篮子" color="黄色" shape="长方体" x="0.820" y="0.030" z="0.6500" size="0.260"/>
  <object id="16" name="桶" color="灰色" shape="圆柱体" x="0.780" y="-0.450" z="0.6500" size="0.220"/>
  <object id="17" name="铃铛" color="黄色" shape="球体" x="0.770" y="-0.430" z="0.6450" size="0.040"/>
  <object id="18" name="咬胶" color="白色" shape="长方体" x="0.800" y="-0.470" z="0.6750" size="0.100"/>
</semantic_map>
