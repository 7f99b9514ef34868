<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="螺丝" color="银色" shape="cylinder" x="0.300" y="0.210" z="0.650" size="0.050"/>
  <object id="2" name="螺丝" color="银色" shape="cylinder" x="0.300" y="0.070" z="0.650" size="0.050"/>
  <object id="3" name="螺丝" color="黑色" shape="cylinder" x="0.300" y="-0.070" z="0.650" size="0.050"/>
  <object id="4" name="螺丝" color="银色" shape="cylinder" x="0.300" y="-0.210" z="0.650" size="0.050"/>
  <object id="5" name="螺丝刀" color="红色" shape="cylinder" x="0.440" y="0.200" z="0.715" size="0.180"/>
  <object id="6" name="螺丝刀" color="黄色" shape="cylinder" x="0.440" y="0.060" z="0.715" size="0.180"/>
  <object id="7" name="扳手" color="银色" shape="irregular" x="0.440" y="-0.080" z="0.725" size="0.200"/>
  <object id="8" name="扳手" color="银色" shape="irregular" x="0.440" y="-0.220" z="0.690" size="0.130"/>
  <object id="9" name="卷尺" color="黄色" shape="box" x="0.580" y="0.180" z="0.665" size="0.080"/>
  <object id="10" name="卷尺" color="黑色" shape="box" x="0.580" y="0.040" z="0.665" size="0.080"/>
  <object id="11" name="手套" color="绿色" shape="irregular" x="0.580" y="-0.100" z="0.725" size="0.200"/>
  <object id="12" name="钳子" color="红色" shape="irregular" x="0.580" y="-0.240" z="0.705" size="0.160"/>
  <object id="13" name="桶" color="红色" shape="cylinder" x="0.400" y="0.470" z="0.650" size="0.260"/>
  <object id="14" name="盒子" color="灰色" shape="box" x="0.400" y="-0.470" z="0.650" size="0.260"/>
  <object id="15" name="盒子" color="红色" shape="box" x="0.780" y="-0.050" z="0.650" size="0.280"/>
  <object id="16" name="螺丝" color="黑色" shape="cylinder" x="0.770" y="-0.020" z="0.650" size="0.050"/>
  <object id="17" name="卷尺" color="黄色" shape="box" x="0.800" y="-0.090" z="0.665" size="0.080"/>
</semantic_map>
