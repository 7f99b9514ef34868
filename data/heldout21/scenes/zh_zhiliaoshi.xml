<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 21: 治疗室 (Chinese values). Front row 5 药瓶 白/棕/白/白/棕; row 2 注射器 大白/小白/小蓝 + 白棉签; row 3 口罩 蓝/绿, 白体温计, 银镊子. TWO WHITE 托盘 front left (14) and front right (15); 蓝盒子 back left (16) holding a 白药瓶 18 and a 白棉签 19; 黄桶 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="药瓶" color="白色" shape="圆柱体" x="0.300" y="0.240" z="0.6600" size="0.070"/>
  <object id="2" name="药瓶" color="棕色" shape="圆柱体" x="0.300" y="0.120" z="0.6600" size="0.070"/>
  <object id="3" name="药瓶" color="白色" shape="圆柱体" x="0.300" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="药瓶" color="白色" shape="圆柱体" x="0.300" y="-0.120" z="0.6600" size="0.070"/>
  <object id="5" name="药瓶" color="棕色" shape="圆柱体" x="0.300" y="-0.240" z="0.6600" size="0.070"/>
  <object id="6" name="注射器" color="白色" shape="圆柱体" x="0.450" y="0.220" z="0.7000" size="0.150"/>
  <object id="7" name="注射器" color="白色" shape="圆柱体" x="0.450" y="0.080" z="0.6700" size="0.090"/>
  <object id="8" name="注射器" color="蓝色" shape="圆柱体" x="0.450" y="-0.060" z="0.6700" size="0.090"/>
  <object id="9" name="棉签" color="白色" shape="圆柱体" x="0.450" y="-0.200" z="0.6650" size="0.080"/>
  <object id="10" name="口罩" color="蓝色" shape="长方体" x="0.600" y="0.180" z="0.7050" size="0.160"/>
  <object id="11" name="口罩" color="绿色" shape="长方体" x="0.600" y="0.030" z="0.7050" size="0.160"/>
  <object id="12" name="体温计" color="白色" shape="圆柱体" x="0.600" y="-0.110" z="0.6850" size="0.120"/>
  <object id="13" name="镊子" color="银色" shape="长方体" x="0.600" y="-0.250" z="0.6850" size="0.120"/>
  <object id="14" name="托盘" color="白色" shape="长方体" x="0.360" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="托盘" color="白色" shape="长方体" x="0.360" y="-0.560" z="0.6500" size="0.280"/>
  <object id="16" name="盒子" color="蓝色" shape="长方体" x="0.780" y="0.380" z="0.6500" size="0.260"/>
  <object id="17" name="桶" color="黄色" shape="圆柱体" x="0.780" y="-0.380" z="0.6500" size="0.260"/>
  <object id="18" name="药瓶" color="白色" shape="圆柱体" x="0.760" y="0.360" z="0.6600" size="0.070"/>
  <object id="19" name="棉签" color="白色" shape="圆柱体" x="0.810" y="0.410" z="0.6650" size="0.080"/>
</semantic_map>
