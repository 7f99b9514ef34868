<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 9: 玩具桌: 前排骰子 白/白/红/白; 第二排汽车 红大/红小/蓝小 + 绿陀螺; 第三排娃娃 粉大/粉小/黄小 + 黄陀螺. 红盒子 (左), 蓝桶 (右), 白托盘 (后, 里面有一个白骰子 16 和一个绿骰子 17). -->
<semantic_map frame="robot">
  <object id="1" name="骰子" color="白色" shape="方形" x="0.300" y="0.200" z="0.6400" size="0.030"/>
  <object id="2" name="骰子" color="白色" shape="方形" x="0.300" y="0.080" z="0.6400" size="0.030"/>
  <object id="3" name="骰子" color="红色" shape="方形" x="0.300" y="-0.040" z="0.6400" size="0.030"/>
  <object id="4" name="骰子" color="白色" shape="方形" x="0.300" y="-0.160" z="0.6400" size="0.030"/>
  <object id="5" name="汽车" color="红色" shape="箱形" x="0.450" y="0.250" z="0.7000" size="0.150"/>
  <object id="6" name="汽车" color="红色" shape="箱形" x="0.450" y="0.080" z="0.6700" size="0.090"/>
  <object id="7" name="汽车" color="蓝色" shape="箱形" x="0.450" y="-0.080" z="0.6700" size="0.090"/>
  <object id="8" name="陀螺" color="绿色" shape="圆锥" x="0.450" y="-0.240" z="0.6550" size="0.060"/>
  <object id="9" name="娃娃" color="粉色" shape="圆柱" x="0.620" y="0.200" z="0.7500" size="0.250"/>
  <object id="10" name="娃娃" color="粉色" shape="圆柱" x="0.620" y="0.020" z="0.7050" size="0.160"/>
  <object id="11" name="娃娃" color="黄色" shape="圆柱" x="0.620" y="-0.160" z="0.7050" size="0.160"/>
  <object id="12" name="陀螺" color="黄色" shape="圆锥" x="0.620" y="-0.320" z="0.6550" size="0.060"/>
  <object id="13" name="盒子" color="红色" shape="箱形" x="0.380" y="0.580" z="0.6500" size="0.260"/>
  <object id="14" name="桶" color="蓝色" shape="圆柱" x="0.400" y="-0.580" z="0.6500" size="0.240"/>
  <object id="15" name="托盘" color="白色" shape="箱形" x="0.795" y="0.000" z="0.6500" size="0.300"/>
  <object id="16" name="骰子" color="白色" shape="方形" x="0.790" y="0.030" z="0.6400" size="0.030"/>
  <object id="17" name="骰子" color="绿色" shape="方形" x="0.810" y="-0.040" z="0.6400" size="0.030"/>
</semantic_map>
