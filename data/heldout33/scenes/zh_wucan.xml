<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 33: 儿童午餐盒打包台 (zh values). Front row 5 果冻 红/橙/红/红/绿; row 2 酸奶 大白 6 / 小白 7 / 小粉 8, 红香肠 9; row 3 奶酪 黄 10 / 黄 11, 橙子 12 (fruit), 绿海苔 13. 粉碗 front left (14) holding a 红果冻 18 and a 黄奶酪 19; TWO BLUE 盒子 on the right, front (15) and back (16); 白篮子 back left (17, empty). -->
<semantic_map frame="robot">
  <object id="1" name="果冻" color="红色" shape="圆柱体" x="0.300" y="0.240" z="0.6500" size="0.050"/>
  <object id="2" name="果冻" color="橙色" shape="圆柱体" x="0.300" y="0.120" z="0.6500" size="0.050"/>
  <object id="3" name="果冻" color="红色" shape="圆柱体" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="果冻" color="红色" shape="圆柱体" x="0.300" y="-0.120" z="0.6500" size="0.050"/>
  <object id="5" name="果冻" color="绿色" shape="圆柱体" x="0.300" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="酸奶" color="白色" shape="圆柱体" x="0.450" y="0.220" z="0.6800" size="0.110"/>
  <object id="7" name="酸奶" color="白色" shape="圆柱体" x="0.450" y="0.080" z="0.6600" size="0.070"/>
  <object id="8" name="酸奶" color="粉色" shape="圆柱体" x="0.450" y="-0.060" z="0.6600" size="0.070"/>
  <object id="9" name="香肠" color="红色" shape="圆柱体" x="0.450" y="-0.200" z="0.6850" size="0.120"/>
  <object id="10" name="奶酪" color="黄色" shape="长方体" x="0.600" y="0.190" z="0.6600" size="0.070"/>
  <object id="11" name="奶酪" color="黄色" shape="长方体" x="0.600" y="0.060" z="0.6600" size="0.070"/>
  <object id="12" name="橙子" color="橙色" shape="球体" x="0.600" y="-0.080" z="0.6650" size="0.080"/>
  <object id="13" name="海苔" color="绿色" shape="长方体" x="0.600" y="-0.220" z="0.6700" size="0.090"/>
  <object id="14" name="碗" color="粉色" shape="圆柱体" x="0.315" y="0.525" z="0.6500" size="0.200"/>
  <object id="15" name="盒子" color="蓝色" shape="长方体" x="0.330" y="-0.540" z="0.6500" size="0.240"/>
  <object id="16" name="盒子" color="蓝色" shape="长方体" x="0.760" y="-0.460" z="0.6500" size="0.240"/>
  <object id="17" name="篮子" color="白色" shape="长方体" x="0.770" y="0.420" z="0.6500" size="0.260"/>
  <object id="18" name="果冻" color="红色" shape="圆柱体" x="0.305" y="0.515" z="0.6500" size="0.050"/>
  <object id="19" name="奶酪" color="黄色" shape="长方体" x="0.335" y="0.545" z="0.6600" size="0.070"/>
</semantic_map>
