<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="杯子" color="红色" shape="圆柱" x="0.300" y="0.300" z="0.6700" size="0.090"/>
  <object id="2" name="杯子" color="粉色" shape="圆柱" x="0.300" y="0.120" z="0.6700" size="0.090"/>
  <object id="3" name="杯子" color="红色" shape="圆柱" x="0.300" y="-0.060" z="0.6700" size="0.090"/>
  <object id="4" name="杯子" color="白色" shape="圆柱" x="0.300" y="-0.240" z="0.6700" size="0.090"/>
  <object id="5" name="橙子" color="橙色" shape="球形" x="0.500" y="0.280" z="0.6650" size="0.080"/>
  <object id="6" name="橙子" color="橙色" shape="球形" x="0.500" y="0.120" z="0.6650" size="0.080"/>
  <object id="7" name="杯子" color="橙色" shape="圆柱" x="0.500" y="-0.050" z="0.6700" size="0.090"/>
  <object id="8" name="苹果" color="绿色" shape="球形" x="0.500" y="-0.220" z="0.6675" size="0.085"/>
  <object id="9" name="苹果" color="绿色" shape="球形" x="0.640" y="-0.100" z="0.6575" size="0.065"/>
  <object id="10" name="苹果" color="红色" shape="球形" x="0.640" y="0.200" z="0.6675" size="0.085"/>
  <object id="11" name="碗" color="橙色" shape="圆柱" x="0.340" y="0.560" z="0.6500" size="0.200"/>
  <object id="12" name="篮子" color="棕色" shape="方形" x="0.340" y="-0.560" z="0.6500" size="0.280"/>
  <object id="13" name="托盘" color="蓝色" shape="方形" x="0.800" y="0.000" z="0.6500" size="0.300"/>
</semantic_map>
