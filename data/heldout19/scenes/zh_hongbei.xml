<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 19: 烘焙角: 前排饼干模 红/绿/红/红/黄; 二排擀面杖 大/小, 打蛋器, 曲奇 棕/白; 三排罐子 白大/白小/蓝小, 面粉; 黑色托盘(左), 白色碗(右), 棕色篮子(后, 里面一块棕色曲奇和一个绿色饼干模) -->
<semantic_map frame="robot">
  <object id="1" name="饼干模" color="红色" shape="星形" x="0.340" y="0.230" z="0.6550" size="0.060"/>
  <object id="2" name="饼干模" color="绿色" shape="星形" x="0.340" y="0.120" z="0.6550" size="0.060"/>
  <object id="3" name="饼干模" color="红色" shape="星形" x="0.340" y="0.010" z="0.6550" size="0.060"/>
  <object id="4" name="饼干模" color="红色" shape="星形" x="0.340" y="-0.100" z="0.6550" size="0.060"/>
  <object id="5" name="饼干模" color="黄色" shape="星形" x="0.340" y="-0.210" z="0.6550" size="0.060"/>
  <object id="6" name="擀面杖" color="棕色" shape="圆柱" x="0.490" y="0.240" z="0.7750" size="0.300"/>
  <object id="7" name="擀面杖" color="棕色" shape="圆柱" x="0.490" y="0.080" z="0.7250" size="0.200"/>
  <object id="8" name="打蛋器" color="银色" shape="圆柱" x="0.490" y="-0.080" z="0.7500" size="0.250"/>
  <object id="9" name="曲奇" color="棕色" shape="圆柱" x="0.490" y="-0.200" z="0.6500" size="0.050"/>
  <object id="10" name="曲奇" color="白色" shape="圆柱" x="0.490" y="-0.300" z="0.6500" size="0.050"/>
  <object id="11" name="罐子" color="白色" shape="圆柱" x="0.640" y="0.200" z="0.6950" size="0.140"/>
  <object id="12" name="罐子" color="白色" shape="圆柱" x="0.640" y="0.050" z="0.6700" size="0.090"/>
  <object id="13" name="罐子" color="蓝色" shape="圆柱" x="0.640" y="-0.100" z="0.6700" size="0.090"/>
  <object id="14" name="面粉" color="白色" shape="箱形" x="0.640" y="-0.260" z="0.7250" size="0.200"/>
  <object id="15" name="托盘" color="黑色" shape="箱形" x="0.410" y="0.570" z="0.6500" size="0.320"/>
  <object id="16" name="碗" color="白色" shape="圆柱" x="0.400" y="-0.560" z="0.6500" size="0.240"/>
  <object id="17" name="篮子" color="棕色" shape="箱形" x="0.860" y="0.060" z="0.6500" size="0.300"/>
  <object id="18" name="曲奇" color="棕色" shape="圆柱" x="0.840" y="0.090" z="0.6500" size="0.050"/>
  <object id="19" name="饼干模" color="绿色" shape="星形" x="0.880" y="0.020" z="0.6550" size="0.060"/>
</semantic_map>
