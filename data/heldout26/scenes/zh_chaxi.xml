<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 26: 茶席 (Chinese values). Front row 5 品茗杯 白/白/绿/白/绿; row 2 公道杯 大白 6 / 小白 7 / 小绿 8, 棕茶宠 9; row 3 闻香杯 白 10 / 白 11, 棕茶夹 12, 黄茶则 13; back row 杯垫 红 14 / 棕 15 / 红 16. TWO BLACK 托盘: left front 17, right back 18; 白碗 right front 19 holding a 绿品茗杯 21 and a 棕茶宠 22; 黄盒子 left back 20 (empty). -->
<semantic_map frame="robot">
  <object id="1" name="品茗杯" color="白色" shape="圆柱体" x="0.295" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="品茗杯" color="白色" shape="圆柱体" x="0.295" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="品茗杯" color="绿色" shape="圆柱体" x="0.295" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="品茗杯" color="白色" shape="圆柱体" x="0.295" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="品茗杯" color="绿色" shape="圆柱体" x="0.295" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="公道杯" color="白色" shape="圆柱体" x="0.440" y="0.230" z="0.6850" size="0.120"/>
  <object id="7" name="公道杯" color="白色" shape="圆柱体" x="0.440" y="0.080" z="0.6650" size="0.080"/>
  <object id="8" name="公道杯" color="绿色" shape="圆柱体" x="0.440" y="-0.070" z="0.6650" size="0.080"/>
  <object id="9" name="茶宠" color="棕色" shape="球体" x="0.440" y="-0.220" z="0.6600" size="0.070"/>
  <object id="10" name="闻香杯" color="白色" shape="圆柱体" x="0.585" y="0.190" z="0.6525" size="0.055"/>
  <object id="11" name="闻香杯" color="白色" shape="圆柱体" x="0.585" y="0.060" z="0.6525" size="0.055"/>
  <object id="12" name="茶夹" color="棕色" shape="长方体" x="0.585" y="-0.080" z="0.7150" size="0.180"/>
  <object id="13" name="茶则" color="黄色" shape="长方体" x="0.585" y="-0.230" z="0.6950" size="0.140"/>
  <object id="14" name="杯垫" color="红色" shape="圆柱体" x="0.715" y="0.140" z="0.6700" size="0.090"/>
  <object id="15" name="杯垫" color="棕色" shape="圆柱体" x="0.715" y="0.010" z="0.6700" size="0.090"/>
  <object id="16" name="杯垫" color="红色" shape="圆柱体" x="0.715" y="-0.120" z="0.6700" size="0.090"/>
  <object id="17" name="托盘" color="黑色" shape="长方体" x="0.345" y="0.565" z="0.6500" size="0.280"/>
  <object id="18" name="托盘" color="黑色" shape="长方体" x="0.775" y="-0.455" z="0.6500" size="0.280"/>
  <object id="19" name="碗" color="白色" shape="圆柱体" x="0.340" y="-0.560" z="0.6500" size="0.200"/>
  <object id="20" name="盒子" color="黄色" shape="长方体" x="0.785" y="0.430" z="0.6500" size="0.240"/>
  <object id="21" name="品茗杯" color="绿色" shape="圆柱体" x="0.320" y="-0.540" z="0.6500" size="0.050"/>
  <object id="22" name="茶宠" color="棕色" shape="球体" x="0.370" y="-0.590" z="0.6600" size="0.070"/>
</semantic_map>
