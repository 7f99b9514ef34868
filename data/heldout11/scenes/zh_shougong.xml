<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 11: 儿童手工桌: 前排蜡笔 红/紫/绿/红/红; 第二排纽扣 金大/金小/粉小 + 胶棒 白/紫; 第三排毛线球 粉大/粉小/蓝小 + 黄剪刀. 粉盒子(左) 蓝盒子(右) 白碗(后, 里面有粉纽扣 18 和绿蜡笔 19). -->
<semantic_map frame="robot">
  <object id="1" name="蜡笔" color="红色" shape="圆柱" x="0.300" y="0.270" z="0.6700" size="0.090"/>
  <object id="2" name="蜡笔" color="紫色" shape="圆柱" x="0.300" y="0.150" z="0.6700" size="0.090"/>
  <object id="3" name="蜡笔" color="绿色" shape="圆柱" x="0.300" y="0.030" z="0.6700" size="0.090"/>
  <object id="4" name="蜡笔" color="红色" shape="圆柱" x="0.300" y="-0.090" z="0.6700" size="0.090"/>
  <object id="5" name="蜡笔" color="红色" shape="圆柱" x="0.300" y="-0.210" z="0.6700" size="0.090"/>
  <object id="6" name="纽扣" color="金色" shape="圆柱" x="0.450" y="0.250" z="0.6500" size="0.050"/>
  <object id="7" name="纽扣" color="金色" shape="圆柱" x="0.450" y="0.130" z="0.6400" size="0.030"/>
  <object id="8" name="纽扣" color="粉色" shape="圆柱" x="0.450" y="0.010" z="0.6400" size="0.030"/>
  <object id="9" name="胶棒" color="白色" shape="圆柱" x="0.450" y="-0.120" z="0.6750" size="0.100"/>
  <object id="10" name="胶棒" color="紫色" shape="圆柱" x="0.450" y="-0.240" z="0.6750" size="0.100"/>
  <object id="11" name="毛线球" color="粉色" shape="球形" x="0.600" y="0.200" z="0.6750" size="0.100"/>
  <object id="12" name="毛线球" color="粉色" shape="球形" x="0.600" y="0.050" z="0.6600" size="0.070"/>
  <object id="13" name="毛线球" color="蓝色" shape="球形" x="0.600" y="-0.100" z="0.6600" size="0.070"/>
  <object id="14" name="剪刀" color="黄色" shape="方形" x="0.600" y="-0.250" z="0.6950" size="0.140"/>
  <object id="15" name="盒子" color="粉色" shape="方形" x="0.330" y="0.560" z="0.6500" size="0.240"/>
  <object id="16" name="盒子" color="蓝色" shape="方形" x="0.330" y="-0.560" z="0.6500" size="0.240"/>
  <object id="17" name="碗" color="白色" shape="圆柱" x="0.800" y="0.000" z="0.6500" size="0.200"/>
  <object id="18" name="纽扣" color="粉色" shape="圆柱" x="0.800" y="0.020" z="0.6400" size="0.030"/>
  <object id="19" name="蜡笔" color="绿色" shape="圆柱" x="0.790" y="-0.030" z="0.6700" size="0.090"/>
</semantic_map>
