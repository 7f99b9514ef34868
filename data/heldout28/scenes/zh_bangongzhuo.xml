<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 28: 办公桌 (Chinese values, 13 loose). Front row 5 原子笔 蓝/蓝/红/黑/蓝 (middle 蓝 = 2, middle of the row = 3); row 2 马克杯 大白 6 / 小白 7 / 小绿 8, 黄便利贴 9; row 3 便利贴 粉 10 / 黄 11, 白立可带 12, 黑订书机 13. TWO BLACK 托盘 on the left, front (14) and back (15); 绿盒子 front right (16); 灰垃圾桶 back right (17). The front 托盘 holds a 黄便利贴 18 and a 红原子笔 19. -->
<semantic_map frame="robot">
  <object id="1" name="原子笔" color="蓝色" shape="圆柱体" x="0.300" y="0.240" z="0.6950" size="0.140"/>
  <object id="2" name="原子笔" color="蓝色" shape="圆柱体" x="0.300" y="0.120" z="0.6950" size="0.140"/>
  <object id="3" name="原子笔" color="红色" shape="圆柱体" x="0.300" y="0.000" z="0.6950" size="0.140"/>
  <object id="4" name="原子笔" color="黑色" shape="圆柱体" x="0.300" y="-0.120" z="0.6950" size="0.140"/>
  <object id="5" name="原子笔" color="蓝色" shape="圆柱体" x="0.300" y="-0.240" z="0.6950" size="0.140"/>
  <object id="6" name="马克杯" color="白色" shape="圆柱体" x="0.440" y="0.220" z="0.6850" size="0.120"/>
  <object id="7" name="马克杯" color="白色" shape="圆柱体" x="0.440" y="0.080" z="0.6675" size="0.085"/>
  <object id="8" name="马克杯" color="绿色" shape="圆柱体" x="0.440" y="-0.060" z="0.6675" size="0.085"/>
  <object id="9" name="便利贴" color="黄色" shape="长方体" x="0.440" y="-0.200" z="0.6630" size="0.076"/>
  <object id="10" name="便利贴" color="粉色" shape="长方体" x="0.580" y="0.200" z="0.6630" size="0.076"/>
  <object id="11" name="便利贴" color="黄色" shape="长方体" x="0.580" y="0.070" z="0.6630" size="0.076"/>
  <object id="12" name="立可带" color="白色" shape="长方体" x="0.580" y="-0.060" z="0.6700" size="0.090"/>
  <object id="13" name="订书机" color="黑色" shape="长方体" x="0.580" y="-0.210" z="0.7000" size="0.150"/>
  <object id="14" name="托盘" color="黑色" shape="长方体" x="0.340" y="0.540" z="0.6500" size="0.280"/>
  <object id="15" name="托盘" color="黑色" shape="长方体" x="0.760" y="0.420" z="0.6500" size="0.280"/>
  <object id="16" name="盒子" color="绿色" shape="长方体" x="0.340" y="-0.540" z="0.6500" size="0.260"/>
  <object id="17" name="垃圾桶" color="灰色" shape="圆柱体" x="0.770" y="-0.400" z="0.6500" size="0.240"/>
  <object id="18" name="便利贴" color="黄色" shape="长方体" x="0.320" y="0.510" z="0.6630" size="0.076"/>
  <object id="19" name="原子笔" color="红色" shape="圆柱体" x="0.360" y="0.570" z="0.6950" size="0.140"/>
</semantic_map>
