<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 24: 花店 (Chinese values). Front row 4 郁金香 红/黄/红/紫 (one size, even); row 2 玫瑰 大红 5 / 小红 6 / 小白 7, 白满天星, 紫丝带; row 3 花瓶 蓝/白/蓝 (one size), 棕花盆. TWO RED 桶 on the left at the same y, front (14) and back (15); 绿篮子 front right (16) holding a 红郁金香 18 and a 紫丝带 19; 白盒子 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="郁金香" color="红色" shape="圆柱体" x="0.310" y="0.210" z="0.7050" size="0.160"/>
  <object id="2" name="郁金香" color="黄色" shape="圆柱体" x="0.310" y="0.070" z="0.7050" size="0.160"/>
  <object id="3" name="郁金香" color="红色" shape="圆柱体" x="0.310" y="-0.070" z="0.7050" size="0.160"/>
  <object id="4" name="郁金香" color="紫色" shape="圆柱体" x="0.310" y="-0.210" z="0.7050" size="0.160"/>
  <object id="5" name="玫瑰" color="红色" shape="圆柱体" x="0.465" y="0.270" z="0.7550" size="0.260"/>
  <object id="6" name="玫瑰" color="红色" shape="圆柱体" x="0.465" y="0.120" z="0.7050" size="0.160"/>
  <object id="7" name="玫瑰" color="白色" shape="圆柱体" x="0.465" y="-0.020" z="0.7050" size="0.160"/>
  <object id="8" name="满天星" color="白色" shape="其他" x="0.465" y="-0.160" z="0.7000" size="0.150"/>
  <object id="9" name="丝带" color="紫色" shape="圆柱体" x="0.465" y="-0.300" z="0.6650" size="0.080"/>
  <object id="10" name="花瓶" color="蓝色" shape="圆柱体" x="0.625" y="0.220" z="0.7250" size="0.200"/>
  <object id="11" name="花瓶" color="白色" shape="圆柱体" x="0.625" y="0.070" z="0.7250" size="0.200"/>
  <object id="12" name="花瓶" color="蓝色" shape="圆柱体" x="0.625" y="-0.080" z="0.7250" size="0.200"/>
  <object id="13" name="花盆" color="棕色" shape="圆柱体" x="0.625" y="-0.230" z="0.7050" size="0.160"/>
  <object id="14" name="桶" color="红色" shape="圆柱体" x="0.330" y="0.480" z="0.6500" size="0.260"/>
  <object id="15" name="桶" color="红色" shape="圆柱体" x="0.780" y="0.480" z="0.6500" size="0.280"/>
  <object id="16" name="篮子" color="绿色" shape="长方体" x="0.340" y="-0.530" z="0.6500" size="0.300"/>
  <object id="17" name="盒子" color="白色" shape="长方体" x="0.780" y="-0.420" z="0.6500" size="0.260"/>
  <object id="18" name="郁金香" color="红色" shape="圆柱体" x="0.310" y="-0.500" z="0.7050" size="0.160"/>
  <object id="19" name="丝带" color="紫色" shape="圆柱体" x="0.380" y="-0.570" z="0.6650" size="0.080"/>
</semantic_map>
