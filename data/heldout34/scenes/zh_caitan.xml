<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 34: 菜摊 (Chinese values). Front row 5 鸭梨 黄/黄/绿/黄/黄; row 2 萝卜 大绿 6 / 小绿 7 / 小白 8, 橙子 9; row 3 胡萝卜 10, 11, 绿豆角 12, 绿苦瓜 13. THREE BROWN 篮子 at the back, left (14, holding a 绿鸭梨 20), middle (15, holding a 胡萝卜 19) and right (16); 红盒子 front left (17) holding a 橙子 21; 白桶 front right (18). -->
<semantic_map frame="robot">
  <object id="1" name="鸭梨" color="黄色" shape="球体" x="0.290" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="鸭梨" color="黄色" shape="球体" x="0.290" y="0.120" z="0.6650" size="0.080"/>
  <object id="3" name="鸭梨" color="绿色" shape="球体" x="0.290" y="0.000" z="0.6650" size="0.080"/>
  <object id="4" name="鸭梨" color="黄色" shape="球体" x="0.290" y="-0.120" z="0.6650" size="0.080"/>
  <object id="5" name="鸭梨" color="黄色" shape="球体" x="0.290" y="-0.240" z="0.6650" size="0.080"/>
  <object id="6" name="萝卜" color="绿色" shape="圆柱体" x="0.440" y="0.220" z="0.7150" size="0.180"/>
  <object id="7" name="萝卜" color="绿色" shape="圆柱体" x="0.440" y="0.050" z="0.6850" size="0.120"/>
  <object id="8" name="萝卜" color="白色" shape="圆柱体" x="0.440" y="-0.100" z="0.6850" size="0.120"/>
  <object id="9" name="橙子" color="橙色" shape="球体" x="0.440" y="-0.250" z="0.6650" size="0.080"/>
  <object id="10" name="胡萝卜" color="橙色" shape="圆柱体" x="0.610" y="0.200" z="0.7000" size="0.150"/>
  <object id="11" name="胡萝卜" color="橙色" shape="圆柱体" x="0.610" y="0.040" z="0.7000" size="0.150"/>
  <object id="12" name="豆角" color="绿色" shape="不规则" x="0.610" y="-0.110" z="0.7150" size="0.180"/>
  <object id="13" name="苦瓜" color="绿色" shape="圆柱体" x="0.610" y="-0.290" z="0.7050" size="0.160"/>
  <object id="14" name="篮子" color="棕色" shape="长方体" x="0.800" y="0.420" z="0.6500" size="0.220"/>
  <object id="15" name="篮子" color="棕色" shape="长方体" x="0.800" y="0.000" z="0.6500" size="0.220"/>
  <object id="16" name="篮子" color="棕色" shape="长方体" x="0.800" y="-0.420" z="0.6500" size="0.220"/>
  <object id="17" name="盒子" color="红色" shape="长方体" x="0.340" y="0.550" z="0.6500" size="0.240"/>
  <object id="18" name="桶" color="白色" shape="圆柱体" x="0.335" y="-0.565" z="0.6500" size="0.240"/>
  <object id="19" name="胡萝卜" color="橙色" shape="圆柱体" x="0.790" y="0.015" z="0.7000" size="0.150"/>
  <object id="20" name="鸭梨" color="绿色" shape="球体" x="0.800" y="0.400" z="0.6650" size="0.080"/>
  <object id="21" name="橙子" color="橙色" shape="球体" x="0.330" y="0.530" z="0.6650" size="0.080"/>
</semantic_map>
