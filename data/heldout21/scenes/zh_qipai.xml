<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 21: 棋牌桌 (Chinese values). Front row 5 棋子 红/黑/红/红/黑; row 2 扑克牌 红/蓝, 沙漏 大黄/小黄; row 3 筹码 绿/绿/白. 黑碗 front left (13) holding a 红棋子 17 and a 黑棋子 18; 绿托盘 front right (14); TWO RED 盒子 at the back, left (15) and right (16). -->
<semantic_map frame="robot">
  <object id="1" name="棋子" color="红色" shape="圆柱体" x="0.300" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="棋子" color="黑色" shape="圆柱体" x="0.300" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="棋子" color="红色" shape="圆柱体" x="0.300" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="棋子" color="红色" shape="圆柱体" x="0.300" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="棋子" color="黑色" shape="圆柱体" x="0.300" y="-0.240" z="0.6450" size="0.040"/>
  <object id="6" name="扑克牌" color="红色" shape="长方体" x="0.450" y="0.200" z="0.6700" size="0.090"/>
  <object id="7" name="扑克牌" color="蓝色" shape="长方体" x="0.450" y="0.050" z="0.6700" size="0.090"/>
  <object id="8" name="沙漏" color="黄色" shape="圆柱体" x="0.450" y="-0.100" z="0.6950" size="0.140"/>
  <object id="9" name="沙漏" color="黄色" shape="圆柱体" x="0.450" y="-0.250" z="0.6700" size="0.090"/>
  <object id="10" name="筹码" color="绿色" shape="圆柱体" x="0.600" y="0.150" z="0.6450" size="0.040"/>
  <object id="11" name="筹码" color="绿色" shape="圆柱体" x="0.600" y="0.000" z="0.6450" size="0.040"/>
  <object id="12" name="筹码" color="白色" shape="圆柱体" x="0.600" y="-0.150" z="0.6450" size="0.040"/>
  <object id="13" name="碗" color="黑色" shape="圆柱体" x="0.320" y="0.560" z="0.6500" size="0.200"/>
  <object id="14" name="托盘" color="绿色" shape="长方体" x="0.360" y="-0.560" z="0.6500" size="0.280"/>
  <object id="15" name="盒子" color="红色" shape="长方体" x="0.780" y="0.400" z="0.6500" size="0.240"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.780" y="-0.400" z="0.6500" size="0.240"/>
  <object id="17" name="棋子" color="红色" shape="圆柱体" x="0.300" y="0.580" z="0.6450" size="0.040"/>
  <object id="18" name="棋子" color="黑色" shape="圆柱体" x="0.340" y="0.530" z="0.6450" size="0.040"/>
</semantic_map>
