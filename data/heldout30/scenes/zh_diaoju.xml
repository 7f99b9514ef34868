<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 30: 钓具摊 (Chinese values). Front row 5 鱼漂 红/红/黄/红/绿; row 2 渔轮 大黑 6 / 小黑 7 / 小银 8 + 灰铅坠 9; row 3 假饵 绿/粉/绿 + 白鱼线 13. TWO GREEN 盒子 on the left at the same y, front (14) and back (15, holding a 粉假饵 18 and a 红鱼漂 19); 白桶 front right (16, holding a 黄鱼漂 20); 黄托盘 back right (17). -->
<semantic_map frame="robot">
  <object id="1" name="鱼漂" color="红色" shape="圆柱体" x="0.300" y="0.220" z="0.6475" size="0.045"/>
  <object id="2" name="鱼漂" color="红色" shape="圆柱体" x="0.300" y="0.110" z="0.6475" size="0.045"/>
  <object id="3" name="鱼漂" color="黄色" shape="圆柱体" x="0.300" y="0.000" z="0.6475" size="0.045"/>
  <object id="4" name="鱼漂" color="红色" shape="圆柱体" x="0.300" y="-0.110" z="0.6475" size="0.045"/>
  <object id="5" name="鱼漂" color="绿色" shape="圆柱体" x="0.300" y="-0.220" z="0.6475" size="0.045"/>
  <object id="6" name="渔轮" color="黑色" shape="圆柱体" x="0.450" y="0.220" z="0.6900" size="0.130"/>
  <object id="7" name="渔轮" color="黑色" shape="圆柱体" x="0.450" y="0.070" z="0.6675" size="0.085"/>
  <object id="8" name="渔轮" color="银色" shape="圆柱体" x="0.450" y="-0.080" z="0.6675" size="0.085"/>
  <object id="9" name="铅坠" color="灰色" shape="球体" x="0.450" y="-0.230" z="0.6425" size="0.035"/>
  <object id="10" name="假饵" color="绿色" shape="长方体" x="0.600" y="0.200" z="0.6600" size="0.070"/>
  <object id="11" name="假饵" color="粉色" shape="长方体" x="0.600" y="0.060" z="0.6600" size="0.070"/>
  <object id="12" name="假饵" color="绿色" shape="长方体" x="0.600" y="-0.080" z="0.6600" size="0.070"/>
  <object id="13" name="鱼线" color="白色" shape="圆柱体" x="0.600" y="-0.240" z="0.6650" size="0.080"/>
  <object id="14" name="盒子" color="绿色" shape="长方体" x="0.330" y="0.460" z="0.6500" size="0.240"/>
  <object id="15" name="盒子" color="绿色" shape="长方体" x="0.770" y="0.460" z="0.6500" size="0.240"/>
  <object id="16" name="桶" color="白色" shape="圆柱体" x="0.540" y="-0.490" z="0.6500" size="0.260"/>
  <object id="17" name="托盘" color="黄色" shape="长方体" x="0.800" y="-0.200" z="0.6500" size="0.260"/>
  <object id="18" name="假饵" color="粉色" shape="长方体" x="0.750" y="0.440" z="0.6600" size="0.070"/>
  <object id="19" name="鱼漂" color="红色" shape="圆柱体" x="0.790" y="0.490" z="0.6475" size="0.045"/>
  <object id="20" name="鱼漂" color="黄色" shape="圆柱体" x="0.530" y="-0.480" z="0.6475" size="0.045"/>
</semantic_map>
