<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="包子" color="白色" shape="球形" x="0.300" y="0.240" z="0.6700" size="0.090"/>
  <object id="2" name="包子" color="白色" shape="球形" x="0.300" y="0.080" z="0.6575" size="0.065"/>
  <object id="3" name="馒头" color="白色" shape="球形" x="0.300" y="-0.080" z="0.6650" size="0.080"/>
  <object id="4" name="包子" color="白色" shape="球形" x="0.300" y="-0.240" z="0.6575" size="0.065"/>
  <object id="5" name="鸡蛋" color="白色" shape="椭球" x="0.450" y="0.220" z="0.6550" size="0.060"/>
  <object id="6" name="鸡蛋" color="棕色" shape="椭球" x="0.450" y="0.070" z="0.6550" size="0.060"/>
  <object id="7" name="鸡蛋" color="白色" shape="椭球" x="0.450" y="-0.080" z="0.6550" size="0.060"/>
  <object id="8" name="面包" color="棕色" shape="椭球" x="0.450" y="-0.250" z="0.6850" size="0.120"/>
  <object id="9" name="橙子" color="橙色" shape="球形" x="0.600" y="0.200" z="0.6650" size="0.080"/>
  <object id="10" name="橘子" color="橙色" shape="球形" x="0.600" y="0.050" z="0.6550" size="0.060"/>
  <object id="11" name="杯子" color="橙色" shape="圆柱" x="0.600" y="-0.120" z="0.6700" size="0.090"/>
  <object id="12" name="桃子" color="粉色" shape="球形" x="0.620" y="-0.290" z="0.6625" size="0.075"/>
  <object id="13" name="鸡蛋" color="白色" shape="椭球" x="0.360" y="-0.550" z="0.6550" size="0.060"/>
  <object id="16" name="橘子" color="绿色" shape="球形" x="0.740" y="0.120" z="0.6550" size="0.060"/>
  <object id="14" name="篮子" color="黄色" shape="箱形" x="0.360" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="碗" color="蓝色" shape="圆柱" x="0.360" y="-0.560" z="0.6500" size="0.240"/>
</semantic_map>
