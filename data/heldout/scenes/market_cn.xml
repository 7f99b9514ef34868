<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out scene "market_cn": Chinese attribute values: peaches, mangoes, strawberries, a plum; bowl (left), basket (right), box (back). Kiwi in the bowl, plum in the basket. Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="桃子" color="粉色" shape="sphere" x="0.380" y="0.150" z="0.667" size="0.085"/>
  <object id="2" name="桃子" color="粉色" shape="sphere" x="0.500" y="0.080" z="0.655" size="0.060"/>
  <object id="3" name="芒果" color="黄色" shape="ellipsoid" x="0.450" y="-0.100" z="0.675" size="0.100"/>
  <object id="4" name="芒果" color="绿色" shape="ellipsoid" x="0.320" y="-0.020" z="0.675" size="0.100"/>
  <object id="5" name="草莓" color="红色" shape="sphere" x="0.550" y="-0.050" z="0.642" size="0.035"/>
  <object id="6" name="草莓" color="红色" shape="sphere" x="0.300" y="0.250" z="0.642" size="0.035"/>
  <object id="7" name="草莓" color="红色" shape="sphere" x="0.600" y="0.180" z="0.642" size="0.035"/>
  <object id="8" name="李子" color="紫色" shape="sphere" x="0.400" y="-0.220" z="0.647" size="0.045"/>
  <object id="9" name="碗" color="白色" shape="cylinder" x="0.400" y="0.420" z="0.650" size="0.200"/>
  <object id="10" name="篮子" color="棕色" shape="box" x="0.400" y="-0.450" z="0.650" size="0.300"/>
  <object id="11" name="盒子" color="黄色" shape="box" x="0.760" y="0.050" z="0.650" size="0.240"/>
  <object id="12" name="猕猴桃" color="棕色" shape="sphere" x="0.410" y="0.400" z="0.655" size="0.060"/>
  <object id="13" name="李子" color="紫色" shape="sphere" x="0.420" y="-0.440" z="0.647" size="0.045"/>
</semantic_map>
