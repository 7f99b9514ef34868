<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 30: 化妆品柜台 (Chinese values), crowded. Front row 6 口红 红/粉/红/紫/红/粉 (even); row 2 指甲油 红/黑/红/粉 + 棕眉笔 11; row 3 粉饼 大黑 12 / 小黑 13 / 小粉 14 + 白香水 15. TWO BLACK 托盘 at the same x, left (16) and right (17); 白盒子 back centre (18, holding a 红口红 20 and a 粉指甲油 21); 粉篮子 back left (19, holding a small black 粉饼 22). -->
<semantic_map frame="robot">
  <object id="1" name="口红" color="红色" shape="圆柱体" x="0.300" y="0.250" z="0.6625" size="0.075"/>
  <object id="2" name="口红" color="粉色" shape="圆柱体" x="0.300" y="0.150" z="0.6625" size="0.075"/>
  <object id="3" name="口红" color="红色" shape="圆柱体" x="0.300" y="0.050" z="0.6625" size="0.075"/>
  <object id="4" name="口红" color="紫色" shape="圆柱体" x="0.300" y="-0.050" z="0.6625" size="0.075"/>
  <object id="5" name="口红" color="红色" shape="圆柱体" x="0.300" y="-0.150" z="0.6625" size="0.075"/>
  <object id="6" name="口红" color="粉色" shape="圆柱体" x="0.300" y="-0.250" z="0.6625" size="0.075"/>
  <object id="7" name="指甲油" color="红色" shape="圆柱体" x="0.440" y="0.240" z="0.6550" size="0.060"/>
  <object id="8" name="指甲油" color="黑色" shape="圆柱体" x="0.440" y="0.100" z="0.6550" size="0.060"/>
  <object id="9" name="指甲油" color="红色" shape="圆柱体" x="0.440" y="-0.040" z="0.6550" size="0.060"/>
  <object id="10" name="指甲油" color="粉色" shape="圆柱体" x="0.440" y="-0.180" z="0.6550" size="0.060"/>
  <object id="11" name="眉笔" color="棕色" shape="圆柱体" x="0.440" y="-0.320" z="0.6950" size="0.140"/>
  <object id="12" name="粉饼" color="黑色" shape="圆柱体" x="0.590" y="0.220" z="0.6800" size="0.110"/>
  <object id="13" name="粉饼" color="黑色" shape="圆柱体" x="0.590" y="0.080" z="0.6625" size="0.075"/>
  <object id="14" name="粉饼" color="粉色" shape="圆柱体" x="0.590" y="-0.060" z="0.6625" size="0.075"/>
  <object id="15" name="香水" color="白色" shape="长方体" x="0.590" y="-0.220" z="0.6850" size="0.120"/>
  <object id="16" name="托盘" color="黑色" shape="长方体" x="0.420" y="0.500" z="0.6500" size="0.260"/>
  <object id="17" name="托盘" color="黑色" shape="长方体" x="0.420" y="-0.500" z="0.6500" size="0.260"/>
  <object id="18" name="盒子" color="白色" shape="长方体" x="0.800" y="0.000" z="0.6500" size="0.240"/>
  <object id="19" name="篮子" color="粉色" shape="长方体" x="0.780" y="0.410" z="0.6500" size="0.240"/>
  <object id="20" name="口红" color="红色" shape="圆柱体" x="0.780" y="-0.030" z="0.6625" size="0.075"/>
  <object id="21" name="指甲油" color="粉色" shape="圆柱体" x="0.820" y="0.030" z="0.6550" size="0.060"/>
  <object id="22" name="粉饼" color="黑色" shape="圆柱体" x="0.780" y="0.420" z="0.6625" size="0.075"/>
</semantic_map>
