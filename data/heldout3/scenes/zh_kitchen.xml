<?xml version="1.0" encoding="utf-8"?>
<!-- held-out set 3: Chinese attribute values. Front row of three white eggs, second row of three brown eggs; 橙子 (orange fruit) next to an orange-coloured cup (橙色杯子); a red apple and a red tomato; a green (unripe) banana; brown 篮子 left, green 篮子 right, white 箱子 at the back; an onion in the left basket, an orange in the box.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="鸡蛋" color="白色" shape="ellipsoid" x="0.320" y="0.140" z="0.652" size="0.055"/>
  <object id="2" name="鸡蛋" color="白色" shape="ellipsoid" x="0.320" y="0.000" z="0.652" size="0.055"/>
  <object id="3" name="鸡蛋" color="白色" shape="ellipsoid" x="0.320" y="-0.140" z="0.652" size="0.055"/>
  <object id="4" name="鸡蛋" color="棕色" shape="ellipsoid" x="0.440" y="0.140" z="0.652" size="0.055"/>
  <object id="5" name="鸡蛋" color="棕色" shape="ellipsoid" x="0.440" y="0.000" z="0.652" size="0.055"/>
  <object id="6" name="鸡蛋" color="棕色" shape="ellipsoid" x="0.440" y="-0.140" z="0.652" size="0.055"/>
  <object id="7" name="橙子" color="橙色" shape="sphere" x="0.570" y="0.170" z="0.665" size="0.080"/>
  <object id="8" name="杯子" color="橙色" shape="cylinder" x="0.570" y="0.020" z="0.665" size="0.080"/>
  <object id="9" name="苹果" color="红色" shape="sphere" x="0.580" y="-0.140" z="0.667" size="0.085"/>
  <object id="10" name="番茄" color="红色" shape="sphere" x="0.300" y="-0.290" z="0.660" size="0.070"/>
  <object id="11" name="香蕉" color="绿色" shape="cylinder" x="0.300" y="0.290" z="0.645" size="0.180"/>
  <object id="12" name="篮子" color="棕色" shape="box" x="0.400" y="0.470" z="0.650" size="0.280"/>
  <object id="13" name="篮子" color="绿色" shape="box" x="0.400" y="-0.480" z="0.650" size="0.280"/>
  <object id="14" name="箱子" color="白色" shape="box" x="0.760" y="0.000" z="0.650" size="0.240"/>
  <object id="15" name="洋葱" color="紫色" shape="sphere" x="0.410" y="0.490" z="0.662" size="0.075"/>
  <object id="16" name="橙子" color="橙色" shape="sphere" x="0.740" y="0.030" z="0.662" size="0.075"/>
</semantic_map>
