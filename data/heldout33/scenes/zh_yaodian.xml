<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 33: 药店柜台 (zh values). Front row 4 胶囊 红/白/红/红 (even: no middle 胶囊; middle red = 3); row 2 喷雾 大绿 5 / 小绿 6 / 小白 7, 蓝退热贴 8; row 3 绷带 白 9 / 白 10 / 白 11, 棕碘伏 12; back row 维生素 黄 13 / 橙 14. 绿托盘 front left (15) holding a 红胶囊 19 and a 白绷带 20; 黄桶 front right (16, empty); TWO WHITE 篮子 at the back, left (17) and right (18). -->
<semantic_map frame="robot">
  <object id="1" name="胶囊" color="红色" shape="圆柱体" x="0.290" y="0.210" z="0.6450" size="0.040"/>
  <object id="2" name="胶囊" color="白色" shape="圆柱体" x="0.290" y="0.070" z="0.6450" size="0.040"/>
  <object id="3" name="胶囊" color="红色" shape="圆柱体" x="0.290" y="-0.070" z="0.6450" size="0.040"/>
  <object id="4" name="胶囊" color="红色" shape="圆柱体" x="0.290" y="-0.210" z="0.6450" size="0.040"/>
  <object id="5" name="喷雾" color="绿色" shape="圆柱体" x="0.440" y="0.230" z="0.7050" size="0.160"/>
  <object id="6" name="喷雾" color="绿色" shape="圆柱体" x="0.440" y="0.080" z="0.6750" size="0.100"/>
  <object id="7" name="喷雾" color="白色" shape="圆柱体" x="0.440" y="-0.070" z="0.6750" size="0.100"/>
  <object id="8" name="退热贴" color="蓝色" shape="长方体" x="0.440" y="-0.220" z="0.6700" size="0.090"/>
  <object id="9" name="绷带" color="白色" shape="圆柱体" x="0.590" y="0.200" z="0.6650" size="0.080"/>
  <object id="10" name="绷带" color="白色" shape="圆柱体" x="0.590" y="0.070" z="0.6650" size="0.080"/>
  <object id="11" name="绷带" color="白色" shape="圆柱体" x="0.590" y="-0.060" z="0.6650" size="0.080"/>
  <object id="12" name="碘伏" color="棕色" shape="圆柱体" x="0.590" y="-0.210" z="0.6800" size="0.110"/>
  <object id="13" name="维生素" color="黄色" shape="圆柱体" x="0.720" y="0.050" z="0.6650" size="0.080"/>
  <object id="14" name="维生素" color="橙色" shape="圆柱体" x="0.720" y="-0.090" z="0.6650" size="0.080"/>
  <object id="15" name="托盘" color="绿色" shape="长方体" x="0.330" y="0.530" z="0.6500" size="0.260"/>
  <object id="16" name="桶" color="黄色" shape="圆柱体" x="0.330" y="-0.530" z="0.6500" size="0.220"/>
  <object id="17" name="篮子" color="白色" shape="长方体" x="0.770" y="0.430" z="0.6500" size="0.260"/>
  <object id="18" name="篮子" color="白色" shape="长方体" x="0.770" y="-0.430" z="0.6500" size="0.260"/>
  <object id="19" name="胶囊" color="红色" shape="圆柱体" x="0.310" y="0.510" z="0.6450" size="0.040"/>
  <object id="20" name="绷带" color="白色" shape="圆柱体" x="0.360" y="0.560" z="0.6650" size="0.080"/>
</semantic_map>
