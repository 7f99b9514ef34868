<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 12: 修车铺 (zh values): front row 4 火花塞 银/银/金/银; row 2 螺母 银大/银小/金小 + 黑手电筒; row 3 灰抹布, 保险丝 红/蓝, 黑车钥匙. TWO ORANGE containers: 橙桶 (left, 13) and 橙盒子 (right, 14); 灰托盘 at the back holds a 红保险丝 (16) and a 银火花塞 (17). -->
<semantic_map frame="robot">
  <object id="1" name="火花塞" color="银" shape="cylinder" x="0.280" y="0.200" z="0.6650" size="0.080"/>
  <object id="2" name="火花塞" color="银" shape="cylinder" x="0.280" y="0.070" z="0.6650" size="0.080"/>
  <object id="3" name="火花塞" color="金" shape="cylinder" x="0.280" y="-0.060" z="0.6650" size="0.080"/>
  <object id="4" name="火花塞" color="银" shape="cylinder" x="0.280" y="-0.190" z="0.6650" size="0.080"/>
  <object id="5" name="螺母" color="银" shape="cylinder" x="0.440" y="0.220" z="0.6650" size="0.080"/>
  <object id="6" name="螺母" color="银" shape="cylinder" x="0.440" y="0.090" z="0.6500" size="0.050"/>
  <object id="7" name="螺母" color="金" shape="cylinder" x="0.440" y="-0.040" z="0.6500" size="0.050"/>
  <object id="8" name="手电筒" color="黑" shape="cylinder" x="0.440" y="-0.200" z="0.7150" size="0.180"/>
  <object id="9" name="抹布" color="灰" shape="box" x="0.600" y="0.180" z="0.7250" size="0.200"/>
  <object id="10" name="保险丝" color="红" shape="box" x="0.600" y="0.030" z="0.6450" size="0.040"/>
  <object id="11" name="保险丝" color="蓝" shape="box" x="0.600" y="-0.100" z="0.6450" size="0.040"/>
  <object id="12" name="车钥匙" color="黑" shape="box" x="0.600" y="-0.240" z="0.6650" size="0.080"/>
  <object id="13" name="桶" color="橙" shape="box" x="0.360" y="0.580" z="0.6500" size="0.240"/>
  <object id="14" name="盒子" color="橙" shape="box" x="0.360" y="-0.580" z="0.6500" size="0.260"/>
  <object id="15" name="托盘" color="灰" shape="box" x="0.810" y="0.010" z="0.6500" size="0.300"/>
  <object id="16" name="保险丝" color="红" shape="box" x="0.800" y="0.040" z="0.6450" size="0.040"/>
  <object id="17" name="火花塞" color="银" shape="cylinder" x="0.830" y="-0.040" z="0.6650" size="0.080"/>
</semantic_map>
