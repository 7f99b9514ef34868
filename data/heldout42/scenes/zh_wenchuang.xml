<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 42: 博物馆文创柜台 (Chinese values). Front row 书签 红/黄/红/红 + 黄纪念币 5; row 2 扇子 大红 6 / 小红 7 / 小白 8; row 3 钥匙扣 蓝 9 / 蓝 10 / 黄 11, 红徽章 12, 白明信片 13; back 绿明信片 14. TWO RED 盒子 on the left at the same y, front (15, empty) and back (16, holding a 蓝钥匙扣 19); 黄篮子 front right (17) holding a 红书签 20 and a 黄纪念币 21; 白托盘 back right (18, empty). -->
<semantic_map frame="robot">
  <object id="1" name="书签" color="红色" shape="长方体" x="0.290" y="0.255" z="0.6850" size="0.120"/>
  <object id="2" name="书签" color="黄色" shape="长方体" x="0.290" y="0.125" z="0.6850" size="0.120"/>
  <object id="3" name="书签" color="红色" shape="长方体" x="0.290" y="-0.005" z="0.6850" size="0.120"/>
  <object id="4" name="书签" color="红色" shape="长方体" x="0.290" y="-0.135" z="0.6850" size="0.120"/>
  <object id="5" name="纪念币" color="黄色" shape="圆柱体" x="0.290" y="-0.265" z="0.6450" size="0.040"/>
  <object id="6" name="扇子" color="红色" shape="长方体" x="0.440" y="0.200" z="0.7450" size="0.240"/>
  <object id="7" name="扇子" color="红色" shape="长方体" x="0.440" y="0.000" z="0.7050" size="0.160"/>
  <object id="8" name="扇子" color="白色" shape="长方体" x="0.440" y="-0.170" z="0.7050" size="0.160"/>
  <object id="9" name="钥匙扣" color="蓝色" shape="长方体" x="0.600" y="0.220" z="0.6600" size="0.070"/>
  <object id="10" name="钥匙扣" color="蓝色" shape="长方体" x="0.600" y="0.090" z="0.6600" size="0.070"/>
  <object id="11" name="钥匙扣" color="黄色" shape="长方体" x="0.600" y="-0.040" z="0.6600" size="0.070"/>
  <object id="12" name="徽章" color="红色" shape="圆柱体" x="0.600" y="-0.170" z="0.6500" size="0.050"/>
  <object id="13" name="明信片" color="白色" shape="长方体" x="0.600" y="-0.310" z="0.7000" size="0.150"/>
  <object id="14" name="明信片" color="绿色" shape="长方体" x="0.740" y="0.030" z="0.7000" size="0.150"/>
  <object id="15" name="盒子" color="红色" shape="长方体" x="0.342" y="0.571" z="0.6500" size="0.220"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.760" y="0.571" z="0.6500" size="0.220"/>
  <object id="17" name="篮子" color="黄色" shape="长方体" x="0.350" y="-0.560" z="0.6500" size="0.260"/>
  <object id="18" name="托盘" color="白色" shape="长方体" x="0.780" y="-0.500" z="0.6500" size="0.300"/>
  <object id="19" name="钥匙扣" color="蓝色" shape="长方体" x="0.750" y="0.550" z="0.6600" size="0.070"/>
  <object id="20" name="书签" color="红色" shape="长方体" x="0.340" y="-0.540" z="0.6850" size="0.120"/>
  <object id="21" name="纪念币" color="黄色" shape="圆柱体" x="0.370" y="-0.590" z="0.6450" size="0.040"/>
</semantic_map>
