<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="茄子" color="紫色" shape="椭球" x="0.300" y="0.220" z="0.7250" size="0.200"/>
  <object id="2" name="茄子" color="紫色" shape="椭球" x="0.300" y="0.020" z="0.6950" size="0.140"/>
  <object id="3" name="茄子" color="紫色" shape="椭球" x="0.300" y="-0.180" z="0.6950" size="0.140"/>
  <object id="4" name="玉米" color="黄色" shape="圆柱" x="0.450" y="0.250" z="0.7250" size="0.200"/>
  <object id="5" name="洋葱" color="紫色" shape="球形" x="0.450" y="0.080" z="0.6650" size="0.080"/>
  <object id="6" name="洋葱" color="黄色" shape="球形" x="0.450" y="-0.080" z="0.6650" size="0.080"/>
  <object id="7" name="洋葱" color="白色" shape="球形" x="0.450" y="-0.240" z="0.6650" size="0.080"/>
  <object id="8" name="西兰花" color="绿色" shape="簇" x="0.600" y="0.250" z="0.7000" size="0.150"/>
  <object id="9" name="樱桃" color="红色" shape="簇" x="0.600" y="0.050" z="0.6550" size="0.060"/>
  <object id="10" name="樱桃" color="红色" shape="簇" x="0.540" y="-0.120" z="0.6550" size="0.060"/>
  <object id="11" name="南瓜" color="橙色" shape="球形" x="0.620" y="-0.300" z="0.7150" size="0.180"/>
  <object id="12" name="玉米" color="黄色" shape="圆柱" x="0.620" y="0.550" z="0.7250" size="0.200"/>
  <object id="13" name="篮子" color="绿色" shape="箱形" x="0.300" y="0.560" z="0.6500" size="0.260"/>
  <object id="14" name="篮子" color="棕色" shape="箱形" x="0.620" y="0.560" z="0.6500" size="0.260"/>
  <object id="15" name="盒子" color="白色" shape="箱形" x="0.460" y="-0.580" z="0.6500" size="0.280"/>
  <object id="16" name="托盘" color="黑色" shape="箱形" x="0.760" y="-0.100" z="0.6500" size="0.300"/>
</semantic_map>
