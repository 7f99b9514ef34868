<?xml version="1.0" encoding="utf-8"?>
<!-- 食品柜（中文属性值）: the pantry of pantry.xml with Chinese values (葡萄, 粉色, 球形 …):
     紫葡萄和绿葡萄在前面，一串樱桃，一排三个杯子（大粉、大红、小粉），一个橙子，一个黄芒果；
     绿色篮子（左），白色盒子（右），蓝色托盘（左后）和红色碗（右后）都在后面，碗里有一个柠檬。
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="葡萄" color="紫色" shape="串"   x="0.300" y="0.200"  z="0.6900" size="0.130"/>
  <object id="2"  name="葡萄" color="绿色" shape="串"   x="0.300" y="-0.050" z="0.6900" size="0.130"/>
  <object id="3"  name="樱桃" color="红色" shape="球形" x="0.300" y="-0.250" z="0.6450" size="0.040"/>
  <object id="4"  name="杯子" color="粉色" shape="圆柱" x="0.450" y="0.200"  z="0.6725" size="0.095"/>
  <object id="5"  name="杯子" color="红色" shape="圆柱" x="0.450" y="0.000"  z="0.6725" size="0.095"/>
  <object id="6"  name="杯子" color="粉色" shape="圆柱" x="0.450" y="-0.200" z="0.6600" size="0.070"/>
  <object id="7"  name="橙子" color="橙色" shape="球形" x="0.580" y="0.100"  z="0.6650" size="0.080"/>
  <object id="8"  name="芒果" color="黄色" shape="球形" x="0.580" y="-0.100" z="0.6800" size="0.110"/>
  <object id="9"  name="篮子" color="绿色" shape="方形" x="0.320" y="0.560"  z="0.6500" size="0.280"/>
  <object id="10" name="盒子" color="白色" shape="方形" x="0.320" y="-0.560" z="0.6500" size="0.280"/>
  <object id="11" name="托盘" color="蓝色" shape="方形" x="0.740" y="0.250"  z="0.6500" size="0.300"/>
  <object id="12" name="碗"   color="红色" shape="圆柱" x="0.740" y="-0.260" z="0.6500" size="0.180"/>
  <object id="13" name="柠檬" color="黄色" shape="球形" x="0.740" y="-0.260" z="0.6600" size="0.070"/>
</semantic_map>
