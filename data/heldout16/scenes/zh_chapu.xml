<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 16: 茶叶和调料架 (Chinese values): front row of 5 茶叶罐 (绿, 红, 绿, 黄, 红; one size); row 2 辣椒 big red 6 / small red 7 / small green 8, 八角, 桂皮; row 3 茶饼 big 10 / small 11, 白盖碗. 红篮子 (left, a red 茶叶罐 18 inside), 白碗 (right), 棕托盘 (back, a 八角 17 inside). -->
<semantic_map frame="robot">
  <object id="1" name="茶叶罐" color="绿色" shape="圆柱形" x="0.300" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="茶叶罐" color="红色" shape="圆柱形" x="0.300" y="0.120" z="0.6650" size="0.080"/>
  <object id="3" name="茶叶罐" color="绿色" shape="圆柱形" x="0.300" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="茶叶罐" color="黄色" shape="圆柱形" x="0.300" y="-0.120" z="0.6650" size="0.080"/>
  <object id="5" name="茶叶罐" color="红色" shape="圆柱形" x="0.300" y="-0.240" z="0.6650" size="0.080"/>
  <object id="6" name="辣椒" color="红色" shape="圆柱形" x="0.450" y="0.220" z="0.6850" size="0.120"/>
  <object id="7" name="辣椒" color="红色" shape="圆柱形" x="0.450" y="0.090" z="0.6600" size="0.070"/>
  <object id="8" name="辣椒" color="绿色" shape="圆柱形" x="0.450" y="-0.040" z="0.6600" size="0.070"/>
  <object id="9" name="八角" color="棕色" shape="球形" x="0.450" y="-0.170" z="0.6500" size="0.050"/>
  <object id="10" name="茶饼" color="棕色" shape="圆柱形" x="0.600" y="0.180" z="0.7050" size="0.160"/>
  <object id="11" name="茶饼" color="棕色" shape="圆柱形" x="0.600" y="0.010" z="0.6800" size="0.110"/>
  <object id="12" name="盖碗" color="白色" shape="球形" x="0.600" y="-0.150" z="0.6750" size="0.100"/>
  <object id="13" name="桂皮" color="棕色" shape="圆柱形" x="0.450" y="-0.300" z="0.6800" size="0.110"/>
  <object id="14" name="篮子" color="红色" shape="长方体" x="0.410" y="0.470" z="0.6500" size="0.280"/>
  <object id="15" name="碗" color="白色" shape="球形" x="0.380" y="-0.500" z="0.6500" size="0.240"/>
  <object id="16" name="托盘" color="棕色" shape="长方体" x="0.780" y="0.000" z="0.6500" size="0.280"/>
  <object id="17" name="八角" color="棕色" shape="球形" x="0.790" y="0.050" z="0.6500" size="0.050"/>
  <object id="18" name="茶叶罐" color="红色" shape="圆柱形" x="0.410" y="0.490" z="0.6650" size="0.080"/>
</semantic_map>
