<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="梨" color="黄色" shape="球形" x="0.300" y="0.220" z="0.6725" size="0.095"/>
  <object id="2" name="梨" color="黄色" shape="球形" x="0.300" y="0.000" z="0.6600" size="0.070"/>
  <object id="3" name="梨" color="黄色" shape="球形" x="0.300" y="-0.220" z="0.6600" size="0.070"/>
  <object id="4" name="苹果" color="红色" shape="球形" x="0.420" y="0.270" z="0.6700" size="0.090"/>
  <object id="5" name="苹果" color="绿色" shape="球形" x="0.420" y="0.090" z="0.6575" size="0.065"/>
  <object id="6" name="苹果" color="红色" shape="球形" x="0.420" y="-0.090" z="0.6575" size="0.065"/>
  <object id="7" name="苹果" color="绿色" shape="球形" x="0.420" y="-0.270" z="0.6700" size="0.090"/>
  <object id="8" name="橙子" color="橙色" shape="球形" x="0.540" y="0.200" z="0.6650" size="0.080"/>
  <object id="9" name="橙子" color="橙色" shape="球形" x="0.540" y="0.000" z="0.6650" size="0.080"/>
  <object id="10" name="橙子" color="橙色" shape="球形" x="0.540" y="-0.200" z="0.6650" size="0.080"/>
  <object id="11" name="香蕉" color="黄色" shape="长条" x="0.660" y="0.300" z="0.7150" size="0.180"/>
  <object id="12" name="篮子" color="绿色" shape="方形" x="0.400" y="0.570" z="0.6500" size="0.280"/>
  <object id="13" name="盒子" color="橙色" shape="方形" x="0.400" y="-0.570" z="0.6500" size="0.280"/>
  <object id="14" name="碗" color="黄色" shape="圆柱" x="0.680" y="-0.050" z="0.6500" size="0.200"/>
</semantic_map>
