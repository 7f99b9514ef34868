<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="勺子" color="白色" shape="长方体" x="0.320" y="0.140" z="0.700" size="0.150"/>
  <object id="2" name="勺子" color="蓝色" shape="长方体" x="0.320" y="0.040" z="0.700" size="0.150"/>
  <object id="3" name="勺子" color="白色" shape="长方体" x="0.320" y="-0.060" z="0.700" size="0.150"/>
  <object id="4" name="叉子" color="银色" shape="长方体" x="0.320" y="-0.180" z="0.705" size="0.160"/>
  <object id="5" name="碟子" color="白色" shape="圆柱形" x="0.470" y="0.220" z="0.725" size="0.200"/>
  <object id="6" name="碟子" color="白色" shape="圆柱形" x="0.470" y="0.050" z="0.695" size="0.140"/>
  <object id="7" name="碟子" color="蓝色" shape="圆柱形" x="0.470" y="-0.100" z="0.695" size="0.140"/>
  <object id="8" name="筷子" color="黑色" shape="长方体" x="0.620" y="0.180" z="0.745" size="0.240"/>
  <object id="9" name="茶壶" color="白色" shape="球形" x="0.620" y="0.000" z="0.715" size="0.180"/>
  <object id="10" name="筷子" color="红色" shape="长方体" x="0.620" y="-0.160" z="0.745" size="0.240"/>
  <object id="11" name="盒子" color="蓝色" shape="长方体" x="0.350" y="0.400" z="0.650" size="0.240"/>
  <object id="12" name="桶" color="蓝色" shape="圆柱形" x="0.400" y="-0.380" z="0.650" size="0.240"/>
  <object id="13" name="托盘" color="白色" shape="长方体" x="0.780" y="0.300" z="0.650" size="0.260"/>
  <object id="14" name="勺子" color="白色" shape="长方体" x="0.780" y="0.310" z="0.700" size="0.150"/>
  <object id="15" name="叉子" color="银色" shape="长方体" x="0.800" y="0.280" z="0.705" size="0.160"/>
</semantic_map>
