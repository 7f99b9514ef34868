<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 31: 烧饼铺柜台 (Chinese values). Front row 5 花卷 白/黄/白/白/黄; row 2 烧饼 大黄 6 / 小黄 7 / 小棕 8, 棕擀面杖 9; row 3 窝头 黄 10, 11, 棕锅盔, 红枣糕. TWO BROWN 篮子 in front, left (14, holding a 白花卷 18 and a 黄窝头 19) and right (15, empty); 白托盘 back left (16); 红盒子 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="花卷" color="白色" shape="圆柱体" x="0.290" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="花卷" color="黄色" shape="圆柱体" x="0.290" y="0.120" z="0.6650" size="0.080"/>
  <object id="3" name="花卷" color="白色" shape="圆柱体" x="0.290" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="花卷" color="白色" shape="圆柱体" x="0.290" y="-0.120" z="0.6650" size="0.080"/>
  <object id="5" name="花卷" color="黄色" shape="圆柱体" x="0.290" y="-0.240" z="0.6650" size="0.080"/>
  <object id="6" name="烧饼" color="黄色" shape="圆柱体" x="0.440" y="0.210" z="0.7050" size="0.160"/>
  <object id="7" name="烧饼" color="黄色" shape="圆柱体" x="0.440" y="0.050" z="0.6800" size="0.110"/>
  <object id="8" name="烧饼" color="棕色" shape="圆柱体" x="0.440" y="-0.100" z="0.6800" size="0.110"/>
  <object id="9" name="擀面杖" color="棕色" shape="圆柱体" x="0.440" y="-0.270" z="0.7750" size="0.300"/>
  <object id="10" name="窝头" color="黄色" shape="圆锥体" x="0.600" y="0.180" z="0.6600" size="0.070"/>
  <object id="11" name="窝头" color="黄色" shape="圆锥体" x="0.600" y="0.060" z="0.6600" size="0.070"/>
  <object id="12" name="锅盔" color="棕色" shape="圆柱体" x="0.600" y="-0.100" z="0.7150" size="0.180"/>
  <object id="13" name="枣糕" color="红色" shape="长方体" x="0.600" y="-0.260" z="0.6850" size="0.120"/>
  <object id="14" name="篮子" color="棕色" shape="长方体" x="0.330" y="0.540" z="0.6500" size="0.260"/>
  <object id="15" name="篮子" color="棕色" shape="长方体" x="0.330" y="-0.540" z="0.6500" size="0.260"/>
  <object id="16" name="托盘" color="白色" shape="长方体" x="0.760" y="0.440" z="0.6500" size="0.280"/>
  <object id="17" name="盒子" color="红色" shape="长方体" x="0.770" y="-0.430" z="0.6500" size="0.240"/>
  <object id="18" name="花卷" color="白色" shape="圆柱体" x="0.310" y="0.520" z="0.6650" size="0.080"/>
  <object id="19" name="窝头" color="黄色" shape="圆锥体" x="0.360" y="0.570" z="0.6600" size="0.070"/>
</semantic_map>
