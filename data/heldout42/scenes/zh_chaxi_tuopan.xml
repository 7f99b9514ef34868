<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 42: 茶席 (Chinese values). Front row 5 茶杯 白/白/绿/白/红; row 2 茶针 黑 6 / 棕 7, 银茶漏 8, 蓝茶巾 9; row 3 茶罐 大绿 10 / 小绿 11 / 小黑 12; back 白茶巾 13. 黑托盘 front left (14) holding a 白茶杯 18 and a 绿茶杯 19; TWO WHITE 碗 on the right at the same y, front (15, empty) and back (16, holding a 黑茶针 20); 棕盒子 back left (17, empty). -->
<semantic_map frame="robot">
  <object id="1" name="茶杯" color="白色" shape="圆柱体" x="0.300" y="0.236" z="0.6500" size="0.050"/>
  <object id="2" name="茶杯" color="白色" shape="圆柱体" x="0.300" y="0.118" z="0.6500" size="0.050"/>
  <object id="3" name="茶杯" color="绿色" shape="圆柱体" x="0.300" y="0.002" z="0.6500" size="0.050"/>
  <object id="4" name="茶杯" color="白色" shape="圆柱体" x="0.300" y="-0.116" z="0.6500" size="0.050"/>
  <object id="5" name="茶杯" color="红色" shape="圆柱体" x="0.300" y="-0.234" z="0.6500" size="0.050"/>
  <object id="6" name="茶针" color="黑色" shape="圆柱体" x="0.450" y="0.220" z="0.6950" size="0.140"/>
  <object id="7" name="茶针" color="棕色" shape="圆柱体" x="0.450" y="0.080" z="0.6950" size="0.140"/>
  <object id="8" name="茶漏" color="银色" shape="圆柱体" x="0.450" y="-0.060" z="0.6650" size="0.080"/>
  <object id="9" name="茶巾" color="蓝色" shape="长方体" x="0.450" y="-0.230" z="0.7250" size="0.200"/>
  <object id="10" name="茶罐" color="绿色" shape="圆柱体" x="0.600" y="0.180" z="0.7000" size="0.150"/>
  <object id="11" name="茶罐" color="绿色" shape="圆柱体" x="0.600" y="0.030" z="0.6750" size="0.100"/>
  <object id="12" name="茶罐" color="黑色" shape="圆柱体" x="0.600" y="-0.120" z="0.6750" size="0.100"/>
  <object id="13" name="茶巾" color="白色" shape="长方体" x="0.740" y="-0.050" z="0.7250" size="0.200"/>
  <object id="14" name="托盘" color="黑色" shape="长方体" x="0.353" y="0.572" z="0.6500" size="0.260"/>
  <object id="15" name="碗" color="白色" shape="圆柱体" x="0.324" y="-0.546" z="0.6500" size="0.200"/>
  <object id="16" name="碗" color="白色" shape="圆柱体" x="0.750" y="-0.546" z="0.6500" size="0.200"/>
  <object id="17" name="盒子" color="棕色" shape="长方体" x="0.770" y="0.450" z="0.6500" size="0.240"/>
  <object id="18" name="茶杯" color="白色" shape="圆柱体" x="0.330" y="0.540" z="0.6500" size="0.050"/>
  <object id="19" name="茶杯" color="绿色" shape="圆柱体" x="0.360" y="0.590" z="0.6500" size="0.050"/>
  <object id="20" name="茶针" color="黑色" shape="圆柱体" x="0.740" y="-0.530" z="0.6950" size="0.140"/>
</semantic_map>
