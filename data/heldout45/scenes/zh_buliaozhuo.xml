<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 45: 布料桌 (Chinese values). 前排 5 个纽扣 绿/绿/白/绿/黑 (middle 3; 绿 1,2,4 middle 2); 第二排 线团 大红 6 / 小红 7 / 小绿 8, 黄皮尺 9; 第三排 碎布 白 10 / 红 11 / 白 12, 银剪刀 13. TWO YELLOW 篮子 on the right at the same y, front (14) and back (15); 红盒子 front left (16) holding a 绿纽扣 18 and a 小红线团 19; 白碗 back left (17), empty. -->
<semantic_map frame="robot">
  <object id="1" name="纽扣" color="绿色" shape="圆柱体" x="0.305" y="0.240" z="0.6400" size="0.030"/>
  <object id="2" name="纽扣" color="绿色" shape="圆柱体" x="0.305" y="0.130" z="0.6400" size="0.030"/>
  <object id="3" name="纽扣" color="白色" shape="圆柱体" x="0.305" y="0.020" z="0.6400" size="0.030"/>
  <object id="4" name="纽扣" color="绿色" shape="圆柱体" x="0.305" y="-0.090" z="0.6400" size="0.030"/>
  <object id="5" name="纽扣" color="黑色" shape="圆柱体" x="0.305" y="-0.200" z="0.6400" size="0.030"/>
  <object id="6" name="线团" color="红色" shape="球体" x="0.460" y="0.230" z="0.6800" size="0.110"/>
  <object id="7" name="线团" color="红色" shape="球体" x="0.460" y="0.090" z="0.6600" size="0.070"/>
  <object id="8" name="线团" color="绿色" shape="球体" x="0.460" y="-0.040" z="0.6600" size="0.070"/>
  <object id="9" name="皮尺" color="黄色" shape="圆柱体" x="0.460" y="-0.180" z="0.6700" size="0.090"/>
  <object id="10" name="碎布" color="白色" shape="长方体" x="0.615" y="0.190" z="0.6900" size="0.130"/>
  <object id="11" name="碎布" color="红色" shape="长方体" x="0.615" y="0.030" z="0.6900" size="0.130"/>
  <object id="12" name="碎布" color="白色" shape="长方体" x="0.615" y="-0.130" z="0.6900" size="0.130"/>
  <object id="13" name="剪刀" color="银色" shape="长方体" x="0.615" y="-0.290" z="0.7150" size="0.180"/>
  <object id="14" name="篮子" color="黄色" shape="长方体" x="0.330" y="-0.500" z="0.6500" size="0.260"/>
  <object id="15" name="篮子" color="黄色" shape="长方体" x="0.780" y="-0.500" z="0.6500" size="0.260"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.350" y="0.505" z="0.6500" size="0.240"/>
  <object id="17" name="碗" color="白色" shape="圆柱体" x="0.780" y="0.450" z="0.6500" size="0.220"/>
  <object id="18" name="纽扣" color="绿色" shape="圆柱体" x="0.330" y="0.490" z="0.6400" size="0.030"/>
  <object id="19" name="线团" color="红色" shape="球体" x="0.370" y="0.530" z="0.6600" size="0.070"/>
</semantic_map>
