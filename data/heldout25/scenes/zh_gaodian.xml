<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 25: 糕点柜 (Chinese values). 前排马卡龙 粉/粉/绿/粉/黄; 第二排泡芙 大黄 6 / 小黄 7 / 小棕 8, 麻花 棕 9 / 黄 10; 第三排蛋黄酥 ×3 (黄), 棕桃酥 14, 白吐司 15. TWO YELLOW 篮子 in front, left (16) and right (17); 银托盘 back left (18) holding a 小棕泡芙 20 and a 粉马卡龙 21; 白盒子 back right (19). -->
<semantic_map frame="robot">
  <object id="1" name="马卡龙" color="粉色" shape="圆柱体" x="0.290" y="0.240" z="0.6475" size="0.045"/>
  <object id="2" name="马卡龙" color="粉色" shape="圆柱体" x="0.290" y="0.120" z="0.6475" size="0.045"/>
  <object id="3" name="马卡龙" color="绿色" shape="圆柱体" x="0.290" y="0.000" z="0.6475" size="0.045"/>
  <object id="4" name="马卡龙" color="粉色" shape="圆柱体" x="0.290" y="-0.120" z="0.6475" size="0.045"/>
  <object id="5" name="马卡龙" color="黄色" shape="圆柱体" x="0.290" y="-0.240" z="0.6475" size="0.045"/>
  <object id="6" name="泡芙" color="黄色" shape="球体" x="0.440" y="0.250" z="0.6700" size="0.090"/>
  <object id="7" name="泡芙" color="黄色" shape="球体" x="0.440" y="0.110" z="0.6550" size="0.060"/>
  <object id="8" name="泡芙" color="棕色" shape="球体" x="0.440" y="-0.030" z="0.6550" size="0.060"/>
  <object id="9" name="麻花" color="棕色" shape="长方体" x="0.440" y="-0.180" z="0.6900" size="0.130"/>
  <object id="10" name="麻花" color="黄色" shape="长方体" x="0.440" y="-0.330" z="0.6900" size="0.130"/>
  <object id="11" name="蛋黄酥" color="黄色" shape="圆柱体" x="0.590" y="0.200" z="0.6550" size="0.060"/>
  <object id="12" name="蛋黄酥" color="黄色" shape="圆柱体" x="0.590" y="0.070" z="0.6550" size="0.060"/>
  <object id="13" name="蛋黄酥" color="黄色" shape="圆柱体" x="0.590" y="-0.060" z="0.6550" size="0.060"/>
  <object id="14" name="桃酥" color="棕色" shape="圆柱体" x="0.590" y="-0.200" z="0.6650" size="0.080"/>
  <object id="15" name="吐司" color="白色" shape="长方体" x="0.600" y="-0.370" z="0.7150" size="0.180"/>
  <object id="16" name="篮子" color="黄色" shape="长方体" x="0.350" y="0.530" z="0.6500" size="0.260"/>
  <object id="17" name="篮子" color="黄色" shape="长方体" x="0.350" y="-0.530" z="0.6500" size="0.260"/>
  <object id="18" name="托盘" color="银色" shape="长方体" x="0.770" y="0.420" z="0.6500" size="0.280"/>
  <object id="19" name="盒子" color="白色" shape="长方体" x="0.790" y="-0.410" z="0.6500" size="0.240"/>
  <object id="20" name="泡芙" color="棕色" shape="球体" x="0.750" y="0.400" z="0.6550" size="0.060"/>
  <object id="21" name="马卡龙" color="粉色" shape="圆柱体" x="0.800" y="0.450" z="0.6475" size="0.045"/>
</semantic_map>
