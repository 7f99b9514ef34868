<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 25: 针线盒 (Chinese values). 前排顶针 银/金/金/银/银; 第二排线轴 大红 6 / 小红 7 / 小白 8, 划粉 白 9 / 蓝 10; 第三排拉链 黑 11 / 红 12, 红针插 13, 黄软尺 14. TWO BLUE 盒子 on the left at the same y, front (15, holding a 小红线轴 19 and a 银顶针 20) and back (16); 白托盘 front right (17); 黄篮子 back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="顶针" color="银色" shape="圆柱体" x="0.300" y="0.240" z="0.6400" size="0.030"/>
  <object id="2" name="顶针" color="金色" shape="圆柱体" x="0.300" y="0.120" z="0.6400" size="0.030"/>
  <object id="3" name="顶针" color="金色" shape="圆柱体" x="0.300" y="0.000" z="0.6400" size="0.030"/>
  <object id="4" name="顶针" color="银色" shape="圆柱体" x="0.300" y="-0.120" z="0.6400" size="0.030"/>
  <object id="5" name="顶针" color="银色" shape="圆柱体" x="0.300" y="-0.240" z="0.6400" size="0.030"/>
  <object id="6" name="线轴" color="红色" shape="圆柱体" x="0.450" y="0.250" z="0.6700" size="0.090"/>
  <object id="7" name="线轴" color="红色" shape="圆柱体" x="0.450" y="0.110" z="0.6550" size="0.060"/>
  <object id="8" name="线轴" color="白色" shape="圆柱体" x="0.450" y="-0.030" z="0.6550" size="0.060"/>
  <object id="9" name="划粉" color="白色" shape="长方体" x="0.450" y="-0.170" z="0.6500" size="0.050"/>
  <object id="10" name="划粉" color="蓝色" shape="长方体" x="0.450" y="-0.300" z="0.6500" size="0.050"/>
  <object id="11" name="拉链" color="黑色" shape="长方体" x="0.600" y="0.220" z="0.7000" size="0.150"/>
  <object id="12" name="拉链" color="红色" shape="长方体" x="0.600" y="0.060" z="0.7000" size="0.150"/>
  <object id="13" name="针插" color="红色" shape="球体" x="0.600" y="-0.100" z="0.6700" size="0.090"/>
  <object id="14" name="软尺" color="黄色" shape="圆柱体" x="0.600" y="-0.250" z="0.6850" size="0.120"/>
  <object id="15" name="盒子" color="蓝色" shape="长方体" x="0.340" y="0.520" z="0.6500" size="0.240"/>
  <object id="16" name="盒子" color="蓝色" shape="长方体" x="0.770" y="0.520" z="0.6500" size="0.240"/>
  <object id="17" name="托盘" color="白色" shape="长方体" x="0.350" y="-0.530" z="0.6500" size="0.280"/>
  <object id="18" name="篮子" color="黄色" shape="长方体" x="0.770" y="-0.440" z="0.6500" size="0.260"/>
  <object id="19" name="线轴" color="红色" shape="圆柱体" x="0.320" y="0.500" z="0.6550" size="0.060"/>
  <object id="20" name="顶针" color="银色" shape="圆柱体" x="0.370" y="0.550" z="0.6400" size="0.030"/>
</semantic_map>
