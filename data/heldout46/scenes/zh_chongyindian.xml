<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 46: 冲印店的桌子（中文值）. 前排 5 个电池 银1/银2/黑3/银4/黑5; 第二排 相框 大红6/小红7/小白8, 黄相册9; 第三排 镜头盖 黑10/白11/黑12, 黑遥控器13. 两个黄篮子在右边 同一个y, 前14/后15; 绿盒子左前16 里有银电池18和黑镜头盖19; 白托盘左后17. -->
<semantic_map frame="robot">
  <object id="1" name="电池" color="银" shape="cylinder" x="0.300" y="0.220" z="0.6500" size="0.050"/>
  <object id="2" name="电池" color="银" shape="cylinder" x="0.300" y="0.110" z="0.6500" size="0.050"/>
  <object id="3" name="电池" color="黑" shape="cylinder" x="0.300" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="电池" color="银" shape="cylinder" x="0.300" y="-0.110" z="0.6500" size="0.050"/>
  <object id="5" name="电池" color="黑" shape="cylinder" x="0.300" y="-0.220" z="0.6500" size="0.050"/>
  <object id="6" name="相框" color="红" shape="box" x="0.460" y="0.240" z="0.7050" size="0.160"/>
  <object id="7" name="相框" color="红" shape="box" x="0.460" y="0.070" z="0.6750" size="0.100"/>
  <object id="8" name="相框" color="白" shape="box" x="0.460" y="-0.090" z="0.6750" size="0.100"/>
  <object id="9" name="相册" color="黄" shape="box" x="0.460" y="-0.250" z="0.6950" size="0.140"/>
  <object id="10" name="镜头盖" color="黑" shape="cylinder" x="0.640" y="0.180" z="0.6525" size="0.055"/>
  <object id="11" name="镜头盖" color="白" shape="cylinder" x="0.640" y="0.060" z="0.6525" size="0.055"/>
  <object id="12" name="镜头盖" color="黑" shape="cylinder" x="0.640" y="-0.060" z="0.6525" size="0.055"/>
  <object id="13" name="遥控器" color="黑" shape="box" x="0.640" y="-0.180" z="0.6650" size="0.080"/>
  <object id="14" name="篮子" color="黄" shape="box" x="0.340" y="-0.460" z="0.6500" size="0.200"/>
  <object id="15" name="篮子" color="黄" shape="box" x="0.780" y="-0.460" z="0.6500" size="0.200"/>
  <object id="16" name="盒子" color="绿" shape="box" x="0.320" y="0.460" z="0.6500" size="0.200"/>
  <object id="17" name="托盘" color="白" shape="box" x="0.800" y="0.400" z="0.6500" size="0.200"/>
  <object id="18" name="电池" color="银" shape="cylinder" x="0.320" y="0.460" z="0.6500" size="0.050"/>
  <object id="19" name="镜头盖" color="黑" shape="cylinder" x="0.340" y="0.430" z="0.6525" size="0.055"/>
</semantic_map>
