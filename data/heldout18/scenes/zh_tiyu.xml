<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 18: 体育器材室: 前排乒乓球 白/橙/白/白/橙; 第二排哑铃 黑大/黑小/红小 + 蓝跳绳; 第三排球拍 红/蓝, 红毽子, 黑护腕. 蓝篮子 (左 14), 蓝桶 (右 15), 黄盒子 (后 16, 里面有白乒乓球 17 和绿毽子 18). -->
<semantic_map frame="robot">
  <object id="1" name="乒乓球" color="白色" shape="球形" x="0.300" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="乒乓球" color="橙色" shape="球形" x="0.300" y="0.130" z="0.6450" size="0.040"/>
  <object id="3" name="乒乓球" color="白色" shape="球形" x="0.300" y="0.010" z="0.6450" size="0.040"/>
  <object id="4" name="乒乓球" color="白色" shape="球形" x="0.300" y="-0.110" z="0.6450" size="0.040"/>
  <object id="5" name="乒乓球" color="橙色" shape="球形" x="0.300" y="-0.230" z="0.6450" size="0.040"/>
  <object id="6" name="哑铃" color="黑色" shape="圆柱" x="0.450" y="0.240" z="0.7350" size="0.220"/>
  <object id="7" name="哑铃" color="黑色" shape="圆柱" x="0.450" y="0.080" z="0.6950" size="0.140"/>
  <object id="8" name="哑铃" color="红色" shape="圆柱" x="0.450" y="-0.070" z="0.6950" size="0.140"/>
  <object id="9" name="跳绳" color="蓝色" shape="圆环" x="0.450" y="-0.240" z="0.7250" size="0.200"/>
  <object id="10" name="球拍" color="红色" shape="扁平" x="0.610" y="0.200" z="0.7750" size="0.300"/>
  <object id="11" name="球拍" color="蓝色" shape="扁平" x="0.610" y="0.000" z="0.7750" size="0.300"/>
  <object id="12" name="毽子" color="红色" shape="锥形" x="0.610" y="-0.180" z="0.6600" size="0.070"/>
  <object id="13" name="护腕" color="黑色" shape="圆环" x="0.610" y="-0.300" z="0.6650" size="0.080"/>
  <object id="14" name="篮子" color="蓝色" shape="方形" x="0.380" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="桶" color="蓝色" shape="圆柱" x="0.400" y="-0.560" z="0.6500" size="0.260"/>
  <object id="16" name="盒子" color="黄色" shape="方形" x="0.800" y="0.100" z="0.6500" size="0.260"/>
  <object id="17" name="乒乓球" color="白色" shape="球形" x="0.790" y="0.130" z="0.6450" size="0.040"/>
  <object id="18" name="毽子" color="绿色" shape="锥形" x="0.820" y="0.060" z="0.6600" size="0.070"/>
</semantic_map>
