<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 37: 首饰工作台 (Chinese values). Front row 5 珍珠 白/白/粉/白/黑; row 2 手镯 大绿 6 / 小绿 7 / 小银 8, 黑放大镜 9; row 3 胸针 红 10 / 金 11 / 红 12, 银项链 13; back row 灰锉刀 14. TWO BLACK 托盘 on the right at the same y, front (15) and back (16, holding a 银手镯 21); 白碗 front left (17) holding a 白珍珠 19 and a 红胸针 20; 绿盒子 back left (18). -->
<semantic_map frame="robot">
  <object id="1" name="珍珠" color="白色" shape="球体" x="0.290" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="珍珠" color="白色" shape="球体" x="0.290" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="珍珠" color="粉色" shape="球体" x="0.290" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="珍珠" color="白色" shape="球体" x="0.290" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="珍珠" color="黑色" shape="球体" x="0.290" y="-0.240" z="0.6450" size="0.040"/>
  <object id="6" name="手镯" color="绿色" shape="圆环" x="0.440" y="0.240" z="0.6750" size="0.100"/>
  <object id="7" name="手镯" color="绿色" shape="圆环" x="0.440" y="0.100" z="0.6600" size="0.070"/>
  <object id="8" name="手镯" color="银色" shape="圆环" x="0.440" y="-0.040" z="0.6600" size="0.070"/>
  <object id="9" name="放大镜" color="黑色" shape="圆柱体" x="0.440" y="-0.200" z="0.6850" size="0.120"/>
  <object id="10" name="胸针" color="红色" shape="长方体" x="0.590" y="0.220" z="0.6500" size="0.050"/>
  <object id="11" name="胸针" color="金色" shape="长方体" x="0.590" y="0.080" z="0.6500" size="0.050"/>
  <object id="12" name="胸针" color="红色" shape="长方体" x="0.590" y="-0.060" z="0.6500" size="0.050"/>
  <object id="13" name="项链" color="银色" shape="长方体" x="0.590" y="-0.220" z="0.7000" size="0.150"/>
  <object id="14" name="锉刀" color="灰色" shape="长方体" x="0.730" y="0.080" z="0.7050" size="0.160"/>
  <object id="15" name="托盘" color="黑色" shape="长方体" x="0.330" y="-0.500" z="0.6500" size="0.260"/>
  <object id="16" name="托盘" color="黑色" shape="长方体" x="0.750" y="-0.500" z="0.6500" size="0.260"/>
  <object id="17" name="碗" color="白色" shape="圆柱体" x="0.340" y="0.500" z="0.6500" size="0.200"/>
  <object id="18" name="盒子" color="绿色" shape="长方体" x="0.760" y="0.420" z="0.6500" size="0.240"/>
  <object id="19" name="珍珠" color="白色" shape="球体" x="0.320" y="0.480" z="0.6450" size="0.040"/>
  <object id="20" name="胸针" color="红色" shape="长方体" x="0.370" y="0.530" z="0.6500" size="0.050"/>
  <object id="21" name="手镯" color="银色" shape="圆环" x="0.750" y="-0.500" z="0.6600" size="0.070"/>
</semantic_map>
