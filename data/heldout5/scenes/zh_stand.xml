<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="桃子" color="粉色" shape="球形" x="0.300" y="0.250" z="0.6650" size="0.080"/>
  <object id="2" name="桃子" color="粉色" shape="球形" x="0.450" y="0.250" z="0.6650" size="0.080"/>
  <object id="3" name="苹果" color="红色" shape="球形" x="0.300" y="0.100" z="0.6700" size="0.090"/>
  <object id="4" name="苹果" color="红色" shape="球形" x="0.450" y="0.100" z="0.6575" size="0.065"/>
  <object id="5" name="芒果" color="黄色" shape="球形" x="0.300" y="-0.050" z="0.6800" size="0.110"/>
  <object id="6" name="芒果" color="绿色" shape="球形" x="0.450" y="-0.050" z="0.6800" size="0.110"/>
  <object id="7" name="猕猴桃" color="棕色" shape="球形" x="0.300" y="-0.200" z="0.6550" size="0.060"/>
  <object id="8" name="柠檬" color="黄色" shape="球形" x="0.450" y="-0.200" z="0.6600" size="0.070"/>
  <object id="9" name="葡萄" color="紫色" shape="串" x="0.560" y="0.050" z="0.6900" size="0.130"/>
  <object id="10" name="猕猴桃" color="棕色" shape="球形" x="0.720" y="-0.280" z="0.6550" size="0.060"/>
  <object id="11" name="篮子" color="棕色" shape="方形" x="0.340" y="0.560" z="0.6500" size="0.280"/>
  <object id="12" name="盒子" color="白色" shape="方形" x="0.340" y="-0.560" z="0.6500" size="0.280"/>
  <object id="13" name="托盘" color="蓝色" shape="方形" x="0.720" y="0.250" z="0.6500" size="0.300"/>
  <object id="14" name="碗" color="红色" shape="圆柱" x="0.720" y="-0.280" z="0.6500" size="0.180"/>
</semantic_map>
