<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 47: 陶艺工作室的上釉桌 (15 loose) -->
<semantic_map frame="robot">
  <object id="1" name="泥团" color="红" shape="sphere" x="0.295" y="0.280" z="0.6600" size="0.070"/>
  <object id="2" name="泥团" color="白" shape="sphere" x="0.295" y="0.165" z="0.6600" size="0.070"/>
  <object id="3" name="泥团" color="红" shape="sphere" x="0.295" y="0.050" z="0.6600" size="0.070"/>
  <object id="4" name="泥团" color="灰" shape="sphere" x="0.295" y="-0.070" z="0.6600" size="0.070"/>
  <object id="5" name="泥团" color="红" shape="sphere" x="0.295" y="-0.185" z="0.6600" size="0.070"/>
  <object id="6" name="泥团" color="白" shape="sphere" x="0.295" y="-0.300" z="0.6600" size="0.070"/>
  <object id="7" name="釉罐" color="蓝" shape="cylinder" x="0.445" y="0.240" z="0.6750" size="0.100"/>
  <object id="8" name="釉罐" color="蓝" shape="cylinder" x="0.445" y="0.110" z="0.6550" size="0.060"/>
  <object id="9" name="釉罐" color="白" shape="cylinder" x="0.445" y="-0.015" z="0.6550" size="0.060"/>
  <object id="10" name="海绵" color="黄" shape="box" x="0.445" y="-0.150" z="0.6650" size="0.080"/>
  <object id="11" name="刮刀" color="银" shape="box" x="0.445" y="-0.275" z="0.6900" size="0.130"/>
  <object id="12" name="刷子" color="黑" shape="cylinder" x="0.595" y="0.185" z="0.7000" size="0.150"/>
  <object id="13" name="刷子" color="红" shape="cylinder" x="0.595" y="0.035" z="0.7000" size="0.150"/>
  <object id="14" name="刷子" color="黑" shape="cylinder" x="0.595" y="-0.115" z="0.7000" size="0.150"/>
  <object id="15" name="海绵" color="蓝" shape="box" x="0.595" y="-0.260" z="0.6650" size="0.080"/>
  <object id="16" name="盒子" color="黄" shape="box" x="0.340" y="0.510" z="0.6500" size="0.240"/>
  <object id="17" name="盒子" color="黄" shape="box" x="0.340" y="-0.520" z="0.6500" size="0.240"/>
  <object id="18" name="篮子" color="棕" shape="box" x="0.776" y="0.449" z="0.6500" size="0.270"/>
  <object id="19" name="托盘" color="白" shape="box" x="0.790" y="-0.420" z="0.6500" size="0.260"/>
  <object id="20" name="泥团" color="红" shape="sphere" x="0.760" y="0.455" z="0.6600" size="0.070"/>
  <object id="21" name="釉罐" color="白" shape="cylinder" x="0.805" y="0.400" z="0.6550" size="0.060"/>
</semantic_map>
