<?xml version="1.0" encoding="utf-8"?>
<!-- held-out set 3: Chinese attribute values. Front row of three red apples (left one big), back row of three green apples (right one big); a ripe and an unripe (green) 橙子; a plum; a kiwi; red 篮子 left, brown 篮子 right, white 箱子 at the back; a small red apple in the left basket, a lemon in the right basket.
     Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="苹果" color="红色" shape="sphere" x="0.340" y="0.160" z="0.670" size="0.090"/>
  <object id="2" name="苹果" color="红色" shape="sphere" x="0.340" y="0.020" z="0.657" size="0.065"/>
  <object id="3" name="苹果" color="红色" shape="sphere" x="0.340" y="-0.130" z="0.657" size="0.065"/>
  <object id="4" name="苹果" color="绿色" shape="sphere" x="0.480" y="0.160" z="0.657" size="0.065"/>
  <object id="5" name="苹果" color="绿色" shape="sphere" x="0.480" y="0.020" z="0.657" size="0.065"/>
  <object id="6" name="苹果" color="绿色" shape="sphere" x="0.480" y="-0.120" z="0.670" size="0.090"/>
  <object id="7" name="橙子" color="橙色" shape="sphere" x="0.300" y="-0.280" z="0.667" size="0.085"/>
  <object id="8" name="橙子" color="绿色" shape="sphere" x="0.580" y="-0.260" z="0.662" size="0.075"/>
  <object id="9" name="李子" color="紫色" shape="sphere" x="0.600" y="0.220" z="0.652" size="0.055"/>
  <object id="10" name="猕猴桃" color="棕色" shape="sphere" x="0.300" y="0.300" z="0.655" size="0.060"/>
  <object id="11" name="篮子" color="红色" shape="box" x="0.420" y="0.470" z="0.650" size="0.280"/>
  <object id="12" name="篮子" color="棕色" shape="box" x="0.420" y="-0.490" z="0.650" size="0.280"/>
  <object id="13" name="箱子" color="白色" shape="box" x="0.780" y="-0.020" z="0.650" size="0.240"/>
  <object id="14" name="苹果" color="红色" shape="sphere" x="0.430" y="0.490" z="0.657" size="0.065"/>
  <object id="15" name="柠檬" color="黄色" shape="ellipsoid" x="0.410" y="-0.500" z="0.662" size="0.075"/>
</semantic_map>
