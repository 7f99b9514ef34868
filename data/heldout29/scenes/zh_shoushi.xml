<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 29: 首饰工作台 jewellery bench (Chinese values). Front row 5 珠子 红/白/白/红/红 (one size); row 2 戒指 大金 6 / 小金 7 / 小银 8, 红钳子 9; row 3 耳环 金 10 / 银 11, 绿吊坠 12, 银镊子 13; row 4 黑钳子 14. TWO GREY 托盘 (felt) on the left, front (15) and back (16); 白碗 front right (17, holding a 红珠子 19 and a 银戒指 20); 红盒子 back right (18, empty). -->
<semantic_map frame="robot">
  <object id="1" name="珠子" color="红色" shape="球体" x="0.300" y="0.240" z="0.6400" size="0.030"/>
  <object id="2" name="珠子" color="白色" shape="球体" x="0.300" y="0.120" z="0.6400" size="0.030"/>
  <object id="3" name="珠子" color="白色" shape="球体" x="0.300" y="0.000" z="0.6400" size="0.030"/>
  <object id="4" name="珠子" color="红色" shape="球体" x="0.300" y="-0.120" z="0.6400" size="0.030"/>
  <object id="5" name="珠子" color="红色" shape="球体" x="0.300" y="-0.240" z="0.6400" size="0.030"/>
  <object id="6" name="戒指" color="金色" shape="圆环" x="0.450" y="0.220" z="0.6475" size="0.045"/>
  <object id="7" name="戒指" color="金色" shape="圆环" x="0.450" y="0.090" z="0.6400" size="0.030"/>
  <object id="8" name="戒指" color="银色" shape="圆环" x="0.450" y="-0.040" z="0.6400" size="0.030"/>
  <object id="9" name="钳子" color="红色" shape="长方体" x="0.450" y="-0.200" z="0.7000" size="0.150"/>
  <object id="10" name="耳环" color="金色" shape="圆环" x="0.600" y="0.200" z="0.6425" size="0.035"/>
  <object id="11" name="耳环" color="银色" shape="圆环" x="0.600" y="0.060" z="0.6425" size="0.035"/>
  <object id="12" name="吊坠" color="绿色" shape="长方体" x="0.600" y="-0.080" z="0.6450" size="0.040"/>
  <object id="13" name="镊子" color="银色" shape="长方体" x="0.600" y="-0.230" z="0.6850" size="0.120"/>
  <object id="14" name="钳子" color="黑色" shape="长方体" x="0.730" y="0.000" z="0.7000" size="0.150"/>
  <object id="15" name="托盘" color="灰色" shape="长方体" x="0.360" y="0.520" z="0.6500" size="0.260"/>
  <object id="16" name="托盘" color="灰色" shape="长方体" x="0.760" y="0.480" z="0.6500" size="0.260"/>
  <object id="17" name="碗" color="白色" shape="圆柱体" x="0.360" y="-0.520" z="0.6500" size="0.160"/>
  <object id="18" name="盒子" color="红色" shape="长方体" x="0.780" y="-0.450" z="0.6500" size="0.200"/>
  <object id="19" name="珠子" color="红色" shape="球体" x="0.350" y="-0.510" z="0.6400" size="0.030"/>
  <object id="20" name="戒指" color="银色" shape="圆环" x="0.380" y="-0.540" z="0.6400" size="0.030"/>
</semantic_map>
