<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 29: 儿童游戏地垫 playroom mat (Chinese values). Front row 4 积木 红/黄/绿/红 (one size); row 2 球 大红 5 / 小红 6 / 小蓝 7 / 大黄 8; row 3 汽车 大蓝 9 / 小蓝 10 / 小红 11, 棕小熊 12; row 4 黄拨浪鼓 13, 蓝积木 14. TWO BLUE 箱子 in front, left (15) and right (16); 黄篮子 back left (17, holding a small green 球 19 and a 红积木 20); 红桶 back right (18, empty). -->
<semantic_map frame="robot">
  <object id="1" name="积木" color="红色" shape="长方体" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="积木" color="黄色" shape="长方体" x="0.300" y="0.080" z="0.6500" size="0.050"/>
  <object id="3" name="积木" color="绿色" shape="长方体" x="0.300" y="-0.080" z="0.6500" size="0.050"/>
  <object id="4" name="积木" color="红色" shape="长方体" x="0.300" y="-0.240" z="0.6500" size="0.050"/>
  <object id="5" name="球" color="红色" shape="球体" x="0.450" y="0.230" z="0.6850" size="0.120"/>
  <object id="6" name="球" color="红色" shape="球体" x="0.450" y="0.080" z="0.6600" size="0.070"/>
  <object id="7" name="球" color="蓝色" shape="球体" x="0.450" y="-0.060" z="0.6600" size="0.070"/>
  <object id="8" name="球" color="黄色" shape="球体" x="0.450" y="-0.220" z="0.6850" size="0.120"/>
  <object id="9" name="汽车" color="蓝色" shape="长方体" x="0.600" y="0.200" z="0.7000" size="0.150"/>
  <object id="10" name="汽车" color="蓝色" shape="长方体" x="0.600" y="0.050" z="0.6700" size="0.090"/>
  <object id="11" name="汽车" color="红色" shape="长方体" x="0.600" y="-0.100" z="0.6700" size="0.090"/>
  <object id="12" name="小熊" color="棕色" shape="长方体" x="0.600" y="-0.260" z="0.7150" size="0.180"/>
  <object id="13" name="拨浪鼓" color="黄色" shape="圆柱体" x="0.740" y="0.100" z="0.6900" size="0.130"/>
  <object id="14" name="积木" color="蓝色" shape="长方体" x="0.740" y="-0.060" z="0.6500" size="0.050"/>
  <object id="15" name="箱子" color="蓝色" shape="长方体" x="0.360" y="0.530" z="0.6500" size="0.300"/>
  <object id="16" name="箱子" color="蓝色" shape="长方体" x="0.360" y="-0.530" z="0.6500" size="0.300"/>
  <object id="17" name="篮子" color="黄色" shape="长方体" x="0.780" y="0.420" z="0.6500" size="0.240"/>
  <object id="18" name="桶" color="红色" shape="圆柱体" x="0.780" y="-0.420" z="0.6500" size="0.200"/>
  <object id="19" name="球" color="绿色" shape="球体" x="0.770" y="0.410" z="0.6600" size="0.070"/>
  <object id="20" name="积木" color="红色" shape="长方体" x="0.800" y="0.440" z="0.6500" size="0.050"/>
</semantic_map>
