<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 40: 桌游之夜 (Chinese values). Front row 4 骨牌 白/黑/白/黑; row 2 卡牌 大红 5 / 小红 6 / 小蓝 7, 白计时器 8; row 3 代币 黄/黄/绿/黄, 棕计分板 13. TWO BLUE 碗 on the left at the same y, front (14, holding a 白骨牌 18) and back (15, holding a 黄代币 19 and a 绿代币 20); 棕盒子 front right (16, empty); 白托盘 back right (17) holding a 小红卡牌 21. -->
<semantic_map frame="robot">
  <object id="1" name="骨牌" color="白色" shape="长方体" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="骨牌" color="黑色" shape="长方体" x="0.300" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="骨牌" color="白色" shape="长方体" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="骨牌" color="黑色" shape="长方体" x="0.300" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="卡牌" color="红色" shape="长方体" x="0.450" y="0.250" z="0.6850" size="0.120"/>
  <object id="6" name="卡牌" color="红色" shape="长方体" x="0.450" y="0.100" z="0.6600" size="0.070"/>
  <object id="7" name="卡牌" color="蓝色" shape="长方体" x="0.450" y="-0.050" z="0.6600" size="0.070"/>
  <object id="8" name="计时器" color="白色" shape="圆柱体" x="0.450" y="-0.210" z="0.6700" size="0.090"/>
  <object id="9" name="代币" color="黄色" shape="圆柱体" x="0.600" y="0.260" z="0.6450" size="0.040"/>
  <object id="10" name="代币" color="黄色" shape="圆柱体" x="0.600" y="0.150" z="0.6450" size="0.040"/>
  <object id="11" name="代币" color="绿色" shape="圆柱体" x="0.600" y="0.040" z="0.6450" size="0.040"/>
  <object id="12" name="代币" color="黄色" shape="圆柱体" x="0.600" y="-0.070" z="0.6450" size="0.040"/>
  <object id="13" name="计分板" color="棕色" shape="长方体" x="0.600" y="-0.240" z="0.7500" size="0.250"/>
  <object id="14" name="碗" color="蓝色" shape="圆柱体" x="0.340" y="0.520" z="0.6500" size="0.220"/>
  <object id="15" name="碗" color="蓝色" shape="圆柱体" x="0.760" y="0.520" z="0.6500" size="0.220"/>
  <object id="16" name="盒子" color="棕色" shape="长方体" x="0.350" y="-0.530" z="0.6500" size="0.260"/>
  <object id="17" name="托盘" color="白色" shape="长方体" x="0.780" y="-0.430" z="0.6500" size="0.300"/>
  <object id="18" name="骨牌" color="白色" shape="长方体" x="0.330" y="0.510" z="0.6500" size="0.050"/>
  <object id="19" name="代币" color="黄色" shape="圆柱体" x="0.750" y="0.530" z="0.6450" size="0.040"/>
  <object id="20" name="代币" color="绿色" shape="圆柱体" x="0.780" y="0.500" z="0.6450" size="0.040"/>
  <object id="21" name="卡牌" color="红色" shape="长方体" x="0.770" y="-0.420" z="0.6600" size="0.070"/>
</semantic_map>
