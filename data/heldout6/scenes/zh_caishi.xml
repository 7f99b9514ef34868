<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="西红柿" color="红色" shape="球形" x="0.300" y="0.250" z="0.6700" size="0.090"/>
  <object id="2" name="西红柿" color="红色" shape="球形" x="0.300" y="0.100" z="0.6550" size="0.060"/>
  <object id="3" name="西红柿" color="绿色" shape="球形" x="0.300" y="-0.050" z="0.6550" size="0.060"/>
  <object id="4" name="黄瓜" color="绿色" shape="圆柱" x="0.480" y="0.250" z="0.7250" size="0.200"/>
  <object id="5" name="黄瓜" color="绿色" shape="圆柱" x="0.480" y="0.050" z="0.7250" size="0.200"/>
  <object id="6" name="土豆" color="棕色" shape="椭球" x="0.480" y="-0.150" z="0.6700" size="0.090"/>
  <object id="7" name="土豆" color="棕色" shape="椭球" x="0.300" y="-0.220" z="0.6575" size="0.065"/>
  <object id="8" name="草莓" color="红色" shape="锥形" x="0.620" y="0.000" z="0.6450" size="0.040"/>
  <object id="9" name="土豆" color="棕色" shape="椭球" x="0.340" y="0.550" z="0.6575" size="0.065"/>
  <object id="10" name="篮子" color="黄色" shape="方形" x="0.340" y="0.550" z="0.6500" size="0.280"/>
  <object id="11" name="盒子" color="绿色" shape="方形" x="0.340" y="-0.550" z="0.6500" size="0.280"/>
</semantic_map>
