<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 32 (zh values): tea-shop packing table. 前排 5 茶包 粉/粉/蓝/粉/蓝; 第二排 茶砖 大棕 6 / 小棕 7 / 小黑 8, 红封口夹 9; 第三排 茶勺 绿 10 / 黄 11, 白干燥剂 12, 13, 红标签 14. TWO WHITE BOXES: 左前 (15) and 右后 (17); 棕篮子 右前 (16) holding a 粉茶包 19; 红托盘 左后 (18) holding a 白干燥剂 20 and a 绿茶勺 21. -->
<semantic_map frame="robot">
  <object id="1" name="茶包" color="粉色" shape="box" x="0.290" y="0.260" z="0.6550" size="0.060"/>
  <object id="2" name="茶包" color="粉色" shape="box" x="0.290" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="茶包" color="蓝色" shape="box" x="0.290" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="茶包" color="粉色" shape="box" x="0.290" y="-0.130" z="0.6550" size="0.060"/>
  <object id="5" name="茶包" color="蓝色" shape="box" x="0.290" y="-0.260" z="0.6550" size="0.060"/>
  <object id="6" name="茶砖" color="棕色" shape="box" x="0.440" y="0.240" z="0.7250" size="0.200"/>
  <object id="7" name="茶砖" color="棕色" shape="box" x="0.440" y="0.050" z="0.6900" size="0.130"/>
  <object id="8" name="茶砖" color="黑色" shape="box" x="0.440" y="-0.110" z="0.6900" size="0.130"/>
  <object id="9" name="封口夹" color="红色" shape="box" x="0.440" y="-0.260" z="0.6600" size="0.070"/>
  <object id="10" name="茶勺" color="绿色" shape="box" x="0.600" y="0.250" z="0.7000" size="0.150"/>
  <object id="11" name="茶勺" color="黄色" shape="box" x="0.600" y="0.090" z="0.7000" size="0.150"/>
  <object id="12" name="干燥剂" color="白色" shape="box" x="0.600" y="-0.040" z="0.6500" size="0.050"/>
  <object id="13" name="干燥剂" color="白色" shape="box" x="0.600" y="-0.150" z="0.6500" size="0.050"/>
  <object id="14" name="标签" color="红色" shape="box" x="0.600" y="-0.270" z="0.6550" size="0.060"/>
  <object id="15" name="盒子" color="白色" shape="box" x="0.350" y="0.510" z="0.6500" size="0.260"/>
  <object id="16" name="篮子" color="棕色" shape="box" x="0.340" y="-0.520" z="0.6500" size="0.280"/>
  <object id="17" name="盒子" color="白色" shape="box" x="0.760" y="-0.420" z="0.6500" size="0.260"/>
  <object id="18" name="托盘" color="红色" shape="box" x="0.770" y="0.410" z="0.6500" size="0.300"/>
  <object id="19" name="茶包" color="粉色" shape="box" x="0.330" y="-0.500" z="0.6550" size="0.060"/>
  <object id="20" name="干燥剂" color="白色" shape="box" x="0.740" y="0.400" z="0.6500" size="0.050"/>
  <object id="21" name="茶勺" color="绿色" shape="box" x="0.790" y="0.450" z="0.7000" size="0.150"/>
</semantic_map>
