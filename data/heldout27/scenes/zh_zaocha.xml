<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 27: 酒店早餐自助 (Chinese values). Front row 5 烧卖 黄/黄/橙/黄/橙; row 2 油条 大黄 6 / 小黄 7 / 小棕 8, 白萝卜糕; row 3 虾饺 白/白/粉, 棕春卷. TWO WHITE 碗 on the left, front (14) and back (16); 红托盘 front right (15) holding a 黄烧卖 18 and a 白虾饺 19; 棕篮子 back right (17) holding a small yellow 油条 20. -->
<semantic_map frame="robot">
  <object id="1" name="烧卖" color="黄色" shape="圆柱体" x="0.300" y="0.260" z="0.6500" size="0.050"/>
  <object id="2" name="烧卖" color="黄色" shape="圆柱体" x="0.300" y="0.130" z="0.6500" size="0.050"/>
  <object id="3" name="烧卖" color="橙色" shape="圆柱体" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="烧卖" color="黄色" shape="圆柱体" x="0.300" y="-0.130" z="0.6500" size="0.050"/>
  <object id="5" name="烧卖" color="橙色" shape="圆柱体" x="0.300" y="-0.260" z="0.6500" size="0.050"/>
  <object id="6" name="油条" color="黄色" shape="长方体" x="0.450" y="0.260" z="0.7350" size="0.220"/>
  <object id="7" name="油条" color="黄色" shape="长方体" x="0.450" y="0.080" z="0.6950" size="0.140"/>
  <object id="8" name="油条" color="棕色" shape="长方体" x="0.450" y="-0.080" z="0.6950" size="0.140"/>
  <object id="9" name="萝卜糕" color="白色" shape="长方体" x="0.450" y="-0.230" z="0.6700" size="0.090"/>
  <object id="10" name="虾饺" color="白色" shape="圆柱体" x="0.610" y="0.210" z="0.6525" size="0.055"/>
  <object id="11" name="虾饺" color="白色" shape="圆柱体" x="0.610" y="0.070" z="0.6525" size="0.055"/>
  <object id="12" name="虾饺" color="粉色" shape="圆柱体" x="0.610" y="-0.070" z="0.6525" size="0.055"/>
  <object id="13" name="春卷" color="棕色" shape="圆柱体" x="0.610" y="-0.220" z="0.6850" size="0.120"/>
  <object id="14" name="碗" color="白色" shape="圆柱体" x="0.340" y="0.530" z="0.6500" size="0.220"/>
  <object id="15" name="托盘" color="红色" shape="长方体" x="0.350" y="-0.540" z="0.6500" size="0.300"/>
  <object id="16" name="碗" color="白色" shape="圆柱体" x="0.790" y="0.440" z="0.6500" size="0.220"/>
  <object id="17" name="篮子" color="棕色" shape="长方体" x="0.800" y="-0.445" z="0.6500" size="0.280"/>
  <object id="18" name="烧卖" color="黄色" shape="圆柱体" x="0.330" y="-0.510" z="0.6500" size="0.050"/>
  <object id="19" name="虾饺" color="白色" shape="圆柱体" x="0.380" y="-0.570" z="0.6525" size="0.055"/>
  <object id="20" name="油条" color="黄色" shape="长方体" x="0.790" y="-0.430" z="0.6950" size="0.140"/>
</semantic_map>
