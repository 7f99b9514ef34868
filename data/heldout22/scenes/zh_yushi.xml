<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 22: 浴室柜 (Chinese values, 14 loose). 前排牙刷 蓝/蓝/白/蓝/绿 (一样大); 第二排肥皂 大白 6 / 小白 7 / 小绿 8, 刮胡刀 黑 9 / 蓝 10; 第三排化妆棉 白 11 / 白 12, 白棉花棒 13, 红牙膏 14. 白色垃圾桶 左前 (15), 里面有化妆棉 19 和棉花棒 20; 黄色托盘 右前 (16), 里面有一支蓝色牙刷 21; 两个蓝色篮子在后面, 左 (17) 右 (18). -->
<semantic_map frame="robot">
  <object id="1" name="牙刷" color="蓝色" shape="圆柱体" x="0.300" y="0.250" z="0.7100" size="0.170"/>
  <object id="2" name="牙刷" color="蓝色" shape="圆柱体" x="0.300" y="0.120" z="0.7100" size="0.170"/>
  <object id="3" name="牙刷" color="白色" shape="圆柱体" x="0.300" y="-0.010" z="0.7100" size="0.170"/>
  <object id="4" name="牙刷" color="蓝色" shape="圆柱体" x="0.300" y="-0.140" z="0.7100" size="0.170"/>
  <object id="5" name="牙刷" color="绿色" shape="圆柱体" x="0.300" y="-0.270" z="0.7100" size="0.170"/>
  <object id="6" name="肥皂" color="白色" shape="长方体" x="0.455" y="0.240" z="0.6725" size="0.095"/>
  <object id="7" name="肥皂" color="白色" shape="长方体" x="0.455" y="0.110" z="0.6550" size="0.060"/>
  <object id="8" name="肥皂" color="绿色" shape="长方体" x="0.455" y="-0.020" z="0.6550" size="0.060"/>
  <object id="9" name="刮胡刀" color="黑色" shape="长方体" x="0.455" y="-0.160" z="0.6950" size="0.140"/>
  <object id="10" name="刮胡刀" color="蓝色" shape="长方体" x="0.455" y="-0.300" z="0.6950" size="0.140"/>
  <object id="11" name="化妆棉" color="白色" shape="圆柱体" x="0.610" y="0.190" z="0.6525" size="0.055"/>
  <object id="12" name="化妆棉" color="白色" shape="圆柱体" x="0.610" y="0.070" z="0.6525" size="0.055"/>
  <object id="13" name="棉花棒" color="白色" shape="圆柱体" x="0.610" y="-0.060" z="0.6600" size="0.070"/>
  <object id="14" name="牙膏" color="红色" shape="圆柱体" x="0.610" y="-0.220" z="0.7100" size="0.170"/>
  <object id="15" name="垃圾桶" color="白色" shape="圆柱体" x="0.340" y="0.580" z="0.6500" size="0.240"/>
  <object id="16" name="托盘" color="黄色" shape="长方体" x="0.355" y="-0.585" z="0.6500" size="0.260"/>
  <object id="17" name="篮子" color="蓝色" shape="长方体" x="0.790" y="0.390" z="0.6500" size="0.260"/>
  <object id="18" name="篮子" color="蓝色" shape="长方体" x="0.790" y="-0.400" z="0.6500" size="0.260"/>
  <object id="19" name="化妆棉" color="白色" shape="圆柱体" x="0.320" y="0.560" z="0.6525" size="0.055"/>
  <object id="20" name="棉花棒" color="白色" shape="圆柱体" x="0.365" y="0.605" z="0.6600" size="0.070"/>
  <object id="21" name="牙刷" color="蓝色" shape="圆柱体" x="0.335" y="-0.560" z="0.7100" size="0.170"/>
</semantic_map>
