<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 17: 菜市场: 前排莲雾 红×3 + 芭乐 绿×2; 二排马铃薯 大/小/小 + 地瓜 红/紫; 三排木瓜 橙/绿 + 高丽菜; 棕色篮子(左), 红色篮子(右, 里面一颗小马铃薯), 白色桶(后, 里面一颗莲雾) -->
<semantic_map frame="robot">
  <object id="1" name="莲雾" color="红色" shape="球形" x="0.300" y="0.240" z="0.6600" size="0.070"/>
  <object id="2" name="莲雾" color="红色" shape="球形" x="0.300" y="0.120" z="0.6600" size="0.070"/>
  <object id="3" name="莲雾" color="红色" shape="球形" x="0.300" y="0.000" z="0.6600" size="0.070"/>
  <object id="4" name="芭乐" color="绿色" shape="球形" x="0.300" y="-0.130" z="0.6650" size="0.080"/>
  <object id="5" name="芭乐" color="绿色" shape="球形" x="0.300" y="-0.260" z="0.6650" size="0.080"/>
  <object id="6" name="马铃薯" color="黄色" shape="球形" x="0.460" y="0.220" z="0.6800" size="0.110"/>
  <object id="7" name="马铃薯" color="黄色" shape="球形" x="0.460" y="0.090" z="0.6600" size="0.070"/>
  <object id="8" name="马铃薯" color="黄色" shape="球形" x="0.460" y="-0.020" z="0.6600" size="0.070"/>
  <object id="9" name="地瓜" color="红色" shape="椭球" x="0.460" y="-0.170" z="0.6950" size="0.140"/>
  <object id="10" name="地瓜" color="紫色" shape="椭球" x="0.460" y="-0.320" z="0.6950" size="0.140"/>
  <object id="11" name="木瓜" color="橙色" shape="椭球" x="0.630" y="0.180" z="0.7150" size="0.180"/>
  <object id="12" name="木瓜" color="绿色" shape="椭球" x="0.630" y="-0.020" z="0.7150" size="0.180"/>
  <object id="13" name="高丽菜" color="绿色" shape="球形" x="0.630" y="-0.240" z="0.7250" size="0.200"/>
  <object id="14" name="篮子" color="棕色" shape="箱形" x="0.380" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="篮子" color="红色" shape="箱形" x="0.380" y="-0.580" z="0.6500" size="0.280"/>
  <object id="16" name="桶" color="白色" shape="圆柱" x="0.850" y="0.080" z="0.6500" size="0.240"/>
  <object id="17" name="马铃薯" color="黄色" shape="球形" x="0.400" y="-0.560" z="0.6600" size="0.070"/>
  <object id="18" name="莲雾" color="红色" shape="球形" x="0.840" y="0.100" z="0.6600" size="0.070"/>
</semantic_map>
