<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 26: 棋具桌 (Chinese values). Front row 5 跳棋 红/红/蓝/红/绿; row 2 麻将 白/绿/白/白 + 橙子 10; row 3 卡片 大蓝 11 / 小蓝 12 / 小橙 13, 黑棋钟 14; back row 绿麻将 15, 黄跳棋 16. TWO RED 盒子 on the left: front 17 (holding a 红跳棋 21 and a 白麻将 22) and back 18 (empty); 白碗 right front 19; 棕篮子 right back 20 holding a 橙子 23. -->
<semantic_map frame="robot">
  <object id="1" name="跳棋" color="红色" shape="球体" x="0.305" y="0.250" z="0.6400" size="0.030"/>
  <object id="2" name="跳棋" color="红色" shape="球体" x="0.305" y="0.130" z="0.6400" size="0.030"/>
  <object id="3" name="跳棋" color="蓝色" shape="球体" x="0.305" y="0.010" z="0.6400" size="0.030"/>
  <object id="4" name="跳棋" color="红色" shape="球体" x="0.305" y="-0.110" z="0.6400" size="0.030"/>
  <object id="5" name="跳棋" color="绿色" shape="球体" x="0.305" y="-0.230" z="0.6400" size="0.030"/>
  <object id="6" name="麻将" color="白色" shape="长方体" x="0.450" y="0.240" z="0.6450" size="0.040"/>
  <object id="7" name="麻将" color="绿色" shape="长方体" x="0.450" y="0.110" z="0.6450" size="0.040"/>
  <object id="8" name="麻将" color="白色" shape="长方体" x="0.450" y="-0.020" z="0.6450" size="0.040"/>
  <object id="9" name="麻将" color="白色" shape="长方体" x="0.450" y="-0.150" z="0.6450" size="0.040"/>
  <object id="10" name="橙子" color="橙色" shape="球体" x="0.450" y="-0.290" z="0.6650" size="0.080"/>
  <object id="11" name="卡片" color="蓝色" shape="长方体" x="0.600" y="0.200" z="0.6850" size="0.120"/>
  <object id="12" name="卡片" color="蓝色" shape="长方体" x="0.600" y="0.060" z="0.6650" size="0.080"/>
  <object id="13" name="卡片" color="橙色" shape="长方体" x="0.600" y="-0.080" z="0.6650" size="0.080"/>
  <object id="14" name="棋钟" color="黑色" shape="长方体" x="0.600" y="-0.240" z="0.7050" size="0.160"/>
  <object id="15" name="麻将" color="绿色" shape="长方体" x="0.735" y="0.080" z="0.6450" size="0.040"/>
  <object id="16" name="跳棋" color="黄色" shape="球体" x="0.735" y="-0.060" z="0.6400" size="0.030"/>
  <object id="17" name="盒子" color="红色" shape="长方体" x="0.340" y="0.565" z="0.6500" size="0.240"/>
  <object id="18" name="盒子" color="红色" shape="长方体" x="0.790" y="0.440" z="0.6500" size="0.240"/>
  <object id="19" name="碗" color="白色" shape="圆柱体" x="0.350" y="-0.560" z="0.6500" size="0.200"/>
  <object id="20" name="篮子" color="棕色" shape="长方体" x="0.785" y="-0.440" z="0.6500" size="0.280"/>
  <object id="21" name="跳棋" color="红色" shape="球体" x="0.320" y="0.545" z="0.6400" size="0.030"/>
  <object id="22" name="麻将" color="白色" shape="长方体" x="0.370" y="0.590" z="0.6450" size="0.040"/>
  <object id="23" name="橙子" color="橙色" shape="球体" x="0.795" y="-0.430" z="0.6650" size="0.080"/>
</semantic_map>
