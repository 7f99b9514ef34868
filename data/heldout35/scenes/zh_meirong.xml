<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 35: 宠物美容台 (Chinese values). Crowded front row of 6, 肉干 and 领结 alternating: 肉干 棕 1 / 领结 红 2 / 肉干 棕 3 / 领结 蓝 4 / 肉干 棕 5 / 领结 红 6; row 2 针梳 大蓝 7 / 小蓝 8 / 小绿 9, 银指甲剪, 白洗耳液; back row 红牵引绳 (long), 嘴套 黑/绿, 黄洗耳液. 绿碗 front left (18) holding a 棕肉干 20 and a 蓝领结 21; 红盒子 front right (19); TWO GREY 托盘 at the back, left (16) and right (17, holding a 银指甲剪 22). -->
<semantic_map frame="robot">
  <object id="1" name="肉干" color="棕色" shape="长方体" x="0.290" y="0.270" z="0.6500" size="0.050"/>
  <object id="2" name="领结" color="红色" shape="长方体" x="0.290" y="0.160" z="0.6550" size="0.060"/>
  <object id="3" name="肉干" color="棕色" shape="长方体" x="0.290" y="0.040" z="0.6500" size="0.050"/>
  <object id="4" name="领结" color="蓝色" shape="长方体" x="0.290" y="-0.070" z="0.6550" size="0.060"/>
  <object id="5" name="肉干" color="棕色" shape="长方体" x="0.290" y="-0.180" z="0.6500" size="0.050"/>
  <object id="6" name="领结" color="红色" shape="长方体" x="0.290" y="-0.290" z="0.6550" size="0.060"/>
  <object id="7" name="针梳" color="蓝色" shape="长方体" x="0.450" y="0.240" z="0.7000" size="0.150"/>
  <object id="8" name="针梳" color="蓝色" shape="长方体" x="0.450" y="0.090" z="0.6750" size="0.100"/>
  <object id="9" name="针梳" color="绿色" shape="长方体" x="0.450" y="-0.050" z="0.6750" size="0.100"/>
  <object id="10" name="指甲剪" color="银色" shape="长方体" x="0.450" y="-0.190" z="0.6700" size="0.090"/>
  <object id="11" name="洗耳液" color="白色" shape="圆柱体" x="0.450" y="-0.320" z="0.6700" size="0.090"/>
  <object id="12" name="牵引绳" color="红色" shape="长方体" x="0.620" y="0.190" z="0.7150" size="0.180"/>
  <object id="13" name="嘴套" color="黑色" shape="长方体" x="0.620" y="-0.020" z="0.6800" size="0.110"/>
  <object id="14" name="嘴套" color="绿色" shape="长方体" x="0.620" y="-0.160" z="0.6800" size="0.110"/>
  <object id="15" name="洗耳液" color="黄色" shape="圆柱体" x="0.620" y="-0.300" z="0.6700" size="0.090"/>
  <object id="16" name="托盘" color="灰色" shape="长方体" x="0.775" y="0.440" z="0.6500" size="0.220"/>
  <object id="17" name="托盘" color="灰色" shape="长方体" x="0.775" y="-0.440" z="0.6500" size="0.220"/>
  <object id="18" name="碗" color="绿色" shape="圆柱体" x="0.330" y="0.510" z="0.6500" size="0.200"/>
  <object id="19" name="盒子" color="红色" shape="长方体" x="0.340" y="-0.510" z="0.6500" size="0.220"/>
  <object id="20" name="肉干" color="棕色" shape="长方体" x="0.320" y="0.490" z="0.6500" size="0.050"/>
  <object id="21" name="领结" color="蓝色" shape="长方体" x="0.360" y="0.550" z="0.6550" size="0.060"/>
  <object id="22" name="指甲剪" color="银色" shape="长方体" x="0.775" y="-0.440" z="0.6700" size="0.090"/>
</semantic_map>
