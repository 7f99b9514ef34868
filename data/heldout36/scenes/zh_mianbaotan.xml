<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 36: 面包芝士摊 (Chinese values). Front row 4 餐包 白/棕/白/白 (even row, middle 白 = 3); row 2 芝士 大黄 5 / 小黄 6 / 小白 7, 棕贝果 8; row 3 黄牛角包 9, 10, 棕法棍 11, 红果酱 12. TWO BROWN 篮子 on the left, front (13, holding a 棕餐包 19) and back (14); 白托盘 front right (15) holding a 棕贝果 17 and a 小白芝士 18; 红盒子 back right (16). -->
<semantic_map frame="robot">
  <object id="1" name="餐包" color="白色" shape="球体" x="0.300" y="0.240" z="0.6650" size="0.080"/>
  <object id="2" name="餐包" color="棕色" shape="球体" x="0.300" y="0.100" z="0.6650" size="0.080"/>
  <object id="3" name="餐包" color="白色" shape="球体" x="0.300" y="-0.040" z="0.6650" size="0.080"/>
  <object id="4" name="餐包" color="白色" shape="球体" x="0.300" y="-0.180" z="0.6650" size="0.080"/>
  <object id="5" name="芝士" color="黄色" shape="长方体" x="0.450" y="0.240" z="0.6900" size="0.130"/>
  <object id="6" name="芝士" color="黄色" shape="长方体" x="0.450" y="0.100" z="0.6650" size="0.080"/>
  <object id="7" name="芝士" color="白色" shape="长方体" x="0.450" y="-0.040" z="0.6650" size="0.080"/>
  <object id="8" name="贝果" color="棕色" shape="圆环" x="0.450" y="-0.200" z="0.6750" size="0.100"/>
  <object id="9" name="牛角包" color="黄色" shape="长方体" x="0.600" y="0.200" z="0.6850" size="0.120"/>
  <object id="10" name="牛角包" color="黄色" shape="长方体" x="0.600" y="0.050" z="0.6850" size="0.120"/>
  <object id="11" name="法棍" color="棕色" shape="圆柱体" x="0.600" y="-0.130" z="0.7650" size="0.280"/>
  <object id="12" name="果酱" color="红色" shape="圆柱体" x="0.600" y="-0.320" z="0.6650" size="0.080"/>
  <object id="13" name="篮子" color="棕色" shape="长方体" x="0.330" y="0.520" z="0.6500" size="0.280"/>
  <object id="14" name="篮子" color="棕色" shape="长方体" x="0.780" y="0.480" z="0.6500" size="0.280"/>
  <object id="15" name="托盘" color="白色" shape="长方体" x="0.330" y="-0.530" z="0.6500" size="0.280"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.790" y="-0.450" z="0.6500" size="0.260"/>
  <object id="17" name="贝果" color="棕色" shape="圆环" x="0.310" y="-0.510" z="0.6750" size="0.100"/>
  <object id="18" name="芝士" color="白色" shape="长方体" x="0.360" y="-0.560" z="0.6650" size="0.080"/>
  <object id="19" name="餐包" color="棕色" shape="球体" x="0.340" y="0.500" z="0.6650" size="0.080"/>
</semantic_map>
