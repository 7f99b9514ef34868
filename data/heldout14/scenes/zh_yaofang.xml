<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 14: 药房货架: 前排眼药水 白/蓝/白/白 (一样大); 第二排纱布卷 白大/白小, 创可贴 粉/黄/粉; 第三排止咳糖浆 棕大/棕小, 白酒精棉, 红药膏. 蓝篮子(左), 蓝盒子(右), 白托盘(后, 里面有蓝眼药水 17 和粉创可贴 18). -->
<semantic_map frame="robot">
  <object id="1" name="眼药水" color="白色" shape="圆柱" x="0.290" y="0.230" z="0.6600" size="0.070"/>
  <object id="2" name="眼药水" color="蓝色" shape="圆柱" x="0.290" y="0.110" z="0.6600" size="0.070"/>
  <object id="3" name="眼药水" color="白色" shape="圆柱" x="0.290" y="-0.010" z="0.6600" size="0.070"/>
  <object id="4" name="眼药水" color="白色" shape="圆柱" x="0.290" y="-0.130" z="0.6600" size="0.070"/>
  <object id="5" name="纱布卷" color="白色" shape="圆柱" x="0.440" y="0.260" z="0.6800" size="0.110"/>
  <object id="6" name="纱布卷" color="白色" shape="圆柱" x="0.440" y="0.140" z="0.6600" size="0.070"/>
  <object id="7" name="创可贴" color="粉色" shape="方形" x="0.440" y="0.020" z="0.6650" size="0.080"/>
  <object id="8" name="创可贴" color="黄色" shape="方形" x="0.440" y="-0.100" z="0.6650" size="0.080"/>
  <object id="9" name="创可贴" color="粉色" shape="方形" x="0.440" y="-0.220" z="0.6650" size="0.080"/>
  <object id="10" name="止咳糖浆" color="棕色" shape="圆柱" x="0.600" y="0.230" z="0.7050" size="0.160"/>
  <object id="11" name="止咳糖浆" color="棕色" shape="圆柱" x="0.600" y="0.080" z="0.6800" size="0.110"/>
  <object id="12" name="酒精棉" color="白色" shape="方形" x="0.600" y="-0.060" z="0.6550" size="0.060"/>
  <object id="13" name="药膏" color="红色" shape="方形" x="0.600" y="-0.200" z="0.6750" size="0.100"/>
  <object id="14" name="篮子" color="蓝色" shape="方形" x="0.330" y="0.560" z="0.6500" size="0.280"/>
  <object id="15" name="盒子" color="蓝色" shape="方形" x="0.340" y="-0.570" z="0.6500" size="0.240"/>
  <object id="16" name="托盘" color="白色" shape="方形" x="0.800" y="-0.050" z="0.6500" size="0.300"/>
  <object id="17" name="眼药水" color="蓝色" shape="圆柱" x="0.790" y="-0.020" z="0.6600" size="0.070"/>
  <object id="18" name="创可贴" color="粉色" shape="方形" x="0.820" y="-0.100" z="0.6650" size="0.080"/>
</semantic_map>
