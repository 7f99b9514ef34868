<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 40: 酒吧吧台 (Chinese values). Front row 5 吸管 红/红/白/红/白; row 2 开瓶器 大银 6 / 小银 7 / 小黑 8, 银量酒器 9; row 3 绿青柠 10, 11, 红樱桃 12, 绿薄荷 13, 橙色搅拌棒 14. 银桶 front right (15) holding a 绿酒瓶 19; TWO BLACK 托盘 at the back, left (16, empty) and right (17, holding a 白吸管 22); 白碗 front left (18) holding a 红樱桃 20 and a 绿青柠 21. -->
<semantic_map frame="robot">
  <object id="1" name="吸管" color="红色" shape="圆柱体" x="0.300" y="0.260" z="0.7150" size="0.180"/>
  <object id="2" name="吸管" color="红色" shape="圆柱体" x="0.300" y="0.130" z="0.7150" size="0.180"/>
  <object id="3" name="吸管" color="白色" shape="圆柱体" x="0.300" y="0.000" z="0.7150" size="0.180"/>
  <object id="4" name="吸管" color="红色" shape="圆柱体" x="0.300" y="-0.130" z="0.7150" size="0.180"/>
  <object id="5" name="吸管" color="白色" shape="圆柱体" x="0.300" y="-0.260" z="0.7150" size="0.180"/>
  <object id="6" name="开瓶器" color="银色" shape="长方体" x="0.450" y="0.240" z="0.6950" size="0.140"/>
  <object id="7" name="开瓶器" color="银色" shape="长方体" x="0.450" y="0.090" z="0.6650" size="0.080"/>
  <object id="8" name="开瓶器" color="黑色" shape="长方体" x="0.450" y="-0.060" z="0.6650" size="0.080"/>
  <object id="9" name="量酒器" color="银色" shape="圆柱体" x="0.450" y="-0.220" z="0.6650" size="0.080"/>
  <object id="10" name="青柠" color="绿色" shape="球体" x="0.600" y="0.240" z="0.6550" size="0.060"/>
  <object id="11" name="青柠" color="绿色" shape="球体" x="0.600" y="0.110" z="0.6550" size="0.060"/>
  <object id="12" name="樱桃" color="红色" shape="球体" x="0.600" y="-0.030" z="0.6450" size="0.040"/>
  <object id="13" name="薄荷" color="绿色" shape="长方体" x="0.600" y="-0.170" z="0.6600" size="0.070"/>
  <object id="14" name="搅拌棒" color="橙色" shape="圆柱体" x="0.600" y="-0.320" z="0.7150" size="0.180"/>
  <object id="15" name="桶" color="银色" shape="圆柱体" x="0.330" y="-0.565" z="0.6500" size="0.220"/>
  <object id="16" name="托盘" color="黑色" shape="长方体" x="0.765" y="0.410" z="0.6500" size="0.280"/>
  <object id="17" name="托盘" color="黑色" shape="长方体" x="0.780" y="-0.380" z="0.6500" size="0.280"/>
  <object id="18" name="碗" color="白色" shape="圆柱体" x="0.350" y="0.540" z="0.6500" size="0.220"/>
  <object id="19" name="酒瓶" color="绿色" shape="圆柱体" x="0.340" y="-0.555" z="0.7750" size="0.300"/>
  <object id="20" name="樱桃" color="红色" shape="球体" x="0.340" y="0.530" z="0.6450" size="0.040"/>
  <object id="21" name="青柠" color="绿色" shape="球体" x="0.370" y="0.560" z="0.6550" size="0.060"/>
  <object id="22" name="吸管" color="白色" shape="圆柱体" x="0.770" y="-0.370" z="0.7150" size="0.180"/>
</semantic_map>
