<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 18: 化学实验室: 前排试管 红/蓝/红/绿/红; 第二排烧杯 白大/白小/蓝小 + 白酒精灯; 第三排白量筒, 黑滴管, 黄护目镜, 红磁铁. 两个白托盘 左 (14) 右 (15) 同一x; 绿桶 (后 16, 里面有蓝试管 17 和黑滴管 18). -->
<semantic_map frame="robot">
  <object id="1" name="试管" color="红色" shape="圆柱" x="0.300" y="0.260" z="0.7000" size="0.150"/>
  <object id="2" name="试管" color="蓝色" shape="圆柱" x="0.300" y="0.140" z="0.7000" size="0.150"/>
  <object id="3" name="试管" color="红色" shape="圆柱" x="0.300" y="0.020" z="0.7000" size="0.150"/>
  <object id="4" name="试管" color="绿色" shape="圆柱" x="0.300" y="-0.100" z="0.7000" size="0.150"/>
  <object id="5" name="试管" color="红色" shape="圆柱" x="0.300" y="-0.220" z="0.7000" size="0.150"/>
  <object id="6" name="烧杯" color="白色" shape="圆柱" x="0.460" y="0.240" z="0.6900" size="0.130"/>
  <object id="7" name="烧杯" color="白色" shape="圆柱" x="0.460" y="0.090" z="0.6650" size="0.080"/>
  <object id="8" name="烧杯" color="蓝色" shape="圆柱" x="0.460" y="-0.050" z="0.6650" size="0.080"/>
  <object id="9" name="酒精灯" color="白色" shape="圆柱" x="0.460" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="量筒" color="白色" shape="圆柱" x="0.620" y="0.220" z="0.7250" size="0.200"/>
  <object id="11" name="滴管" color="黑色" shape="圆柱" x="0.620" y="0.060" z="0.6700" size="0.090"/>
  <object id="12" name="护目镜" color="黄色" shape="方形" x="0.620" y="-0.100" z="0.7050" size="0.160"/>
  <object id="13" name="磁铁" color="红色" shape="方形" x="0.620" y="-0.250" z="0.6550" size="0.060"/>
  <object id="14" name="托盘" color="白色" shape="方形" x="0.330" y="0.560" z="0.6500" size="0.240"/>
  <object id="15" name="托盘" color="白色" shape="方形" x="0.330" y="-0.560" z="0.6500" size="0.240"/>
  <object id="16" name="桶" color="绿色" shape="圆柱" x="0.800" y="0.150" z="0.6500" size="0.260"/>
  <object id="17" name="试管" color="蓝色" shape="圆柱" x="0.790" y="0.180" z="0.7000" size="0.150"/>
  <object id="18" name="滴管" color="黑色" shape="圆柱" x="0.810" y="0.110" z="0.6700" size="0.090"/>
</semantic_map>
