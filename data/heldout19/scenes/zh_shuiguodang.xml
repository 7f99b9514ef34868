<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 19: 水果档: 前排杨桃 黄/青/黄/黄/青; 二排百香果 紫/紫/黄, 枇杷 橙×2, 橙子; 三排释迦 大/小, 龙眼×2; 绿色篮子(左), 红色篮子(右), 橙色盒子(后, 里面一颗龙眼和一个枇杷) -->
<semantic_map frame="robot">
  <object id="1" name="杨桃" color="黄色" shape="椭球" x="0.330" y="0.250" z="0.6800" size="0.110"/>
  <object id="2" name="杨桃" color="绿色" shape="椭球" x="0.330" y="0.130" z="0.6800" size="0.110"/>
  <object id="3" name="杨桃" color="黄色" shape="椭球" x="0.330" y="0.010" z="0.6800" size="0.110"/>
  <object id="4" name="杨桃" color="黄色" shape="椭球" x="0.330" y="-0.110" z="0.6800" size="0.110"/>
  <object id="5" name="杨桃" color="绿色" shape="椭球" x="0.330" y="-0.230" z="0.6800" size="0.110"/>
  <object id="6" name="百香果" color="紫色" shape="球形" x="0.480" y="0.240" z="0.6600" size="0.070"/>
  <object id="7" name="百香果" color="紫色" shape="球形" x="0.480" y="0.130" z="0.6600" size="0.070"/>
  <object id="8" name="百香果" color="黄色" shape="球形" x="0.480" y="0.020" z="0.6600" size="0.070"/>
  <object id="9" name="枇杷" color="橙色" shape="椭球" x="0.480" y="-0.100" z="0.6500" size="0.050"/>
  <object id="10" name="枇杷" color="橙色" shape="椭球" x="0.480" y="-0.200" z="0.6500" size="0.050"/>
  <object id="11" name="橙子" color="橙色" shape="球形" x="0.480" y="-0.310" z="0.6650" size="0.080"/>
  <object id="12" name="释迦" color="绿色" shape="球形" x="0.640" y="0.180" z="0.6850" size="0.120"/>
  <object id="13" name="释迦" color="绿色" shape="球形" x="0.640" y="0.030" z="0.6675" size="0.085"/>
  <object id="14" name="龙眼" color="棕色" shape="球形" x="0.640" y="-0.120" z="0.6450" size="0.040"/>
  <object id="15" name="龙眼" color="棕色" shape="球形" x="0.640" y="-0.220" z="0.6450" size="0.040"/>
  <object id="16" name="篮子" color="绿色" shape="箱形" x="0.400" y="0.560" z="0.6500" size="0.280"/>
  <object id="17" name="篮子" color="红色" shape="箱形" x="0.420" y="-0.570" z="0.6500" size="0.280"/>
  <object id="18" name="盒子" color="橙色" shape="箱形" x="0.850" y="0.060" z="0.6500" size="0.260"/>
  <object id="19" name="龙眼" color="棕色" shape="球形" x="0.830" y="0.080" z="0.6450" size="0.040"/>
  <object id="20" name="枇杷" color="橙色" shape="椭球" x="0.870" y="0.030" z="0.6500" size="0.050"/>
</semantic_map>
