<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 46: 照相馆的柜台（中文值）. 前排 5 个胶卷 黄1/黄2/黑3/黄4/黑5; 第二排 镜头 大黑6/小黑7/小白8, 红相机带9; 第三排 存储卡 蓝10/红11/蓝12, 银滤镜13. 两个蓝篮子在前面 同一个x, 左14/右15; 红盒子左后16 里有黄胶卷18和蓝存储卡19; 白托盘右后17. -->
<semantic_map frame="robot">
  <object id="1" name="胶卷" color="黄" shape="cylinder" x="0.300" y="0.260" z="0.6450" size="0.040"/>
  <object id="2" name="胶卷" color="黄" shape="cylinder" x="0.300" y="0.150" z="0.6450" size="0.040"/>
  <object id="3" name="胶卷" color="黑" shape="cylinder" x="0.300" y="0.040" z="0.6450" size="0.040"/>
  <object id="4" name="胶卷" color="黄" shape="cylinder" x="0.300" y="-0.070" z="0.6450" size="0.040"/>
  <object id="5" name="胶卷" color="黑" shape="cylinder" x="0.300" y="-0.180" z="0.6450" size="0.040"/>
  <object id="6" name="镜头" color="黑" shape="cylinder" x="0.460" y="0.250" z="0.6750" size="0.100"/>
  <object id="7" name="镜头" color="黑" shape="cylinder" x="0.460" y="0.110" z="0.6550" size="0.060"/>
  <object id="8" name="镜头" color="白" shape="cylinder" x="0.460" y="-0.030" z="0.6550" size="0.060"/>
  <object id="9" name="相机带" color="红" shape="box" x="0.460" y="-0.170" z="0.6700" size="0.090"/>
  <object id="10" name="存储卡" color="蓝" shape="box" x="0.615" y="0.210" z="0.6425" size="0.035"/>
  <object id="11" name="存储卡" color="红" shape="box" x="0.615" y="0.090" z="0.6425" size="0.035"/>
  <object id="12" name="存储卡" color="蓝" shape="box" x="0.615" y="-0.030" z="0.6425" size="0.035"/>
  <object id="13" name="滤镜" color="银" shape="cylinder" x="0.615" y="-0.150" z="0.6600" size="0.070"/>
  <object id="14" name="篮子" color="蓝" shape="box" x="0.320" y="0.470" z="0.6500" size="0.200"/>
  <object id="15" name="篮子" color="蓝" shape="box" x="0.320" y="-0.440" z="0.6500" size="0.200"/>
  <object id="16" name="盒子" color="红" shape="box" x="0.820" y="0.360" z="0.6500" size="0.200"/>
  <object id="17" name="托盘" color="白" shape="box" x="0.820" y="-0.360" z="0.6500" size="0.200"/>
  <object id="18" name="胶卷" color="黄" shape="cylinder" x="0.820" y="0.360" z="0.6450" size="0.040"/>
  <object id="19" name="存储卡" color="蓝" shape="box" x="0.840" y="0.330" z="0.6425" size="0.035"/>
</semantic_map>
