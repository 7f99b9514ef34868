<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 9: 零食桌: 前排柿子 橙/橙/青 + 橙子 + 红枣; 第二排饼干 棕大/棕小/白小 + 巧克力 + 红枣; 第三排糖 红/红/绿 + 黄薯片. 黄篮子 (左), 橙色碗 (右), 蓝盒子 (左后, 里面有蓝薯片 18 和白糖 19). -->
<semantic_map frame="robot">
  <object id="1" name="柿子" color="橙色" shape="球形" x="0.300" y="0.230" z="0.6650" size="0.080"/>
  <object id="2" name="柿子" color="橙色" shape="球形" x="0.300" y="0.110" z="0.6650" size="0.080"/>
  <object id="3" name="柿子" color="绿色" shape="球形" x="0.300" y="-0.010" z="0.6650" size="0.080"/>
  <object id="4" name="橙子" color="橙色" shape="球形" x="0.300" y="-0.140" z="0.6675" size="0.085"/>
  <object id="5" name="枣" color="红色" shape="椭球" x="0.300" y="-0.260" z="0.6425" size="0.035"/>
  <object id="6" name="饼干" color="棕色" shape="圆柱" x="0.460" y="0.240" z="0.6700" size="0.090"/>
  <object id="7" name="饼干" color="棕色" shape="圆柱" x="0.460" y="0.110" z="0.6550" size="0.060"/>
  <object id="8" name="饼干" color="白色" shape="圆柱" x="0.460" y="-0.020" z="0.6550" size="0.060"/>
  <object id="9" name="巧克力" color="棕色" shape="箱形" x="0.460" y="-0.160" z="0.6750" size="0.100"/>
  <object id="10" name="枣" color="红色" shape="椭球" x="0.460" y="-0.300" z="0.6425" size="0.035"/>
  <object id="11" name="糖" color="红色" shape="球形" x="0.630" y="0.150" z="0.6400" size="0.030"/>
  <object id="12" name="糖" color="红色" shape="球形" x="0.630" y="0.020" z="0.6400" size="0.030"/>
  <object id="13" name="糖" color="绿色" shape="球形" x="0.630" y="-0.110" z="0.6400" size="0.030"/>
  <object id="14" name="薯片" color="黄色" shape="箱形" x="0.630" y="-0.280" z="0.7250" size="0.200"/>
  <object id="15" name="篮子" color="黄色" shape="箱形" x="0.350" y="0.580" z="0.6500" size="0.260"/>
  <object id="16" name="碗" color="橙色" shape="圆柱" x="0.350" y="-0.580" z="0.6500" size="0.220"/>
  <object id="17" name="盒子" color="蓝色" shape="箱形" x="0.800" y="0.350" z="0.6500" size="0.260"/>
  <object id="18" name="薯片" color="蓝色" shape="箱形" x="0.790" y="0.360" z="0.7250" size="0.200"/>
  <object id="19" name="糖" color="白色" shape="球形" x="0.810" y="0.320" z="0.6400" size="0.030"/>
</semantic_map>
