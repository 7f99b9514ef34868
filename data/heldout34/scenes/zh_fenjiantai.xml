<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 34: 五金店分拣台 (Chinese values). Front row 5 膨胀管 黄/红/黄/黄/红; row 2 角码 大银 6 / 小银 7 / 小黑 8, 白门吸 9; row 3 扎带 黑 10 / 白 11, 插销 银 12 / 黑 13; row 4 银拉手 14. TWO BLUE 托盘 on the left at the same y, front (15) and back (16, holding a 黑扎带 21); 红桶 front right (17) holding a 小银角码 19; 黄盒子 back right (18) holding a 黄膨胀管 20. -->
<semantic_map frame="robot">
  <object id="1" name="膨胀管" color="黄色" shape="圆柱体" x="0.290" y="0.230" z="0.6450" size="0.040"/>
  <object id="2" name="膨胀管" color="红色" shape="圆柱体" x="0.290" y="0.110" z="0.6450" size="0.040"/>
  <object id="3" name="膨胀管" color="黄色" shape="圆柱体" x="0.290" y="-0.010" z="0.6450" size="0.040"/>
  <object id="4" name="膨胀管" color="黄色" shape="圆柱体" x="0.290" y="-0.130" z="0.6450" size="0.040"/>
  <object id="5" name="膨胀管" color="红色" shape="圆柱体" x="0.290" y="-0.250" z="0.6450" size="0.040"/>
  <object id="6" name="角码" color="银色" shape="长方体" x="0.440" y="0.210" z="0.6900" size="0.130"/>
  <object id="7" name="角码" color="银色" shape="长方体" x="0.440" y="0.060" z="0.6650" size="0.080"/>
  <object id="8" name="角码" color="黑色" shape="长方体" x="0.440" y="-0.090" z="0.6650" size="0.080"/>
  <object id="9" name="门吸" color="白色" shape="圆柱体" x="0.440" y="-0.240" z="0.6600" size="0.070"/>
  <object id="10" name="扎带" color="黑色" shape="不规则" x="0.590" y="0.210" z="0.6750" size="0.100"/>
  <object id="11" name="扎带" color="白色" shape="不规则" x="0.590" y="0.070" z="0.6750" size="0.100"/>
  <object id="12" name="插销" color="银色" shape="长方体" x="0.590" y="-0.070" z="0.6700" size="0.090"/>
  <object id="13" name="插销" color="黑色" shape="长方体" x="0.590" y="-0.210" z="0.6700" size="0.090"/>
  <object id="14" name="拉手" color="银色" shape="长方体" x="0.720" y="0.060" z="0.6950" size="0.140"/>
  <object id="15" name="托盘" color="蓝色" shape="长方体" x="0.320" y="0.530" z="0.6500" size="0.260"/>
  <object id="16" name="托盘" color="蓝色" shape="长方体" x="0.770" y="0.530" z="0.6500" size="0.260"/>
  <object id="17" name="桶" color="红色" shape="圆柱体" x="0.340" y="-0.540" z="0.6500" size="0.240"/>
  <object id="18" name="盒子" color="黄色" shape="长方体" x="0.770" y="-0.420" z="0.6500" size="0.240"/>
  <object id="19" name="角码" color="银色" shape="长方体" x="0.330" y="-0.520" z="0.6650" size="0.080"/>
  <object id="20" name="膨胀管" color="黄色" shape="圆柱体" x="0.760" y="-0.400" z="0.6450" size="0.040"/>
  <object id="21" name="扎带" color="黑色" shape="不规则" x="0.790" y="0.510" z="0.6750" size="0.100"/>
</semantic_map>
