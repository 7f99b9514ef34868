<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 38: toy-shop restocking table (Chinese values). Front row 4 悠悠球 蓝/红/蓝/黄 (even); row 2 恐龙 大绿 5 / 小绿 6 / 小红 7, 蓝水枪 8; row 3 拼图 大黄 9 / 小黄 10, 风车 红 11 / 黄 12. 两个红盒子 on the right at the same y, front (13, holding a 蓝悠悠球 19) and back (14); 黄桶 front left (15); 绿篮子 back left (16) holding a 小绿恐龙 17 and a 红悠悠球 18. -->
<semantic_map frame="robot">
  <object id="1" name="悠悠球" color="蓝色" shape="sphere" x="0.310" y="0.210" z="0.6550" size="0.060"/>
  <object id="2" name="悠悠球" color="红色" shape="sphere" x="0.310" y="0.070" z="0.6550" size="0.060"/>
  <object id="3" name="悠悠球" color="蓝色" shape="sphere" x="0.310" y="-0.070" z="0.6550" size="0.060"/>
  <object id="4" name="悠悠球" color="黄色" shape="sphere" x="0.310" y="-0.210" z="0.6550" size="0.060"/>
  <object id="5" name="恐龙" color="绿色" shape="box" x="0.460" y="0.250" z="0.7050" size="0.160"/>
  <object id="6" name="恐龙" color="绿色" shape="box" x="0.460" y="0.080" z="0.6700" size="0.090"/>
  <object id="7" name="恐龙" color="红色" shape="box" x="0.460" y="-0.050" z="0.6700" size="0.090"/>
  <object id="8" name="水枪" color="蓝色" shape="box" x="0.460" y="-0.210" z="0.7000" size="0.150"/>
  <object id="9" name="拼图" color="黄色" shape="box" x="0.640" y="0.230" z="0.7150" size="0.180"/>
  <object id="10" name="拼图" color="黄色" shape="box" x="0.640" y="0.050" z="0.6800" size="0.110"/>
  <object id="11" name="风车" color="红色" shape="cylinder" x="0.640" y="-0.100" z="0.6950" size="0.140"/>
  <object id="12" name="风车" color="黄色" shape="cylinder" x="0.640" y="-0.250" z="0.6950" size="0.140"/>
  <object id="13" name="盒子" color="红色" shape="box" x="0.330" y="-0.480" z="0.6500" size="0.240"/>
  <object id="14" name="盒子" color="红色" shape="box" x="0.790" y="-0.470" z="0.6500" size="0.260"/>
  <object id="15" name="桶" color="黄色" shape="cylinder" x="0.330" y="0.470" z="0.6500" size="0.220"/>
  <object id="16" name="篮子" color="绿色" shape="box" x="0.800" y="0.440" z="0.6500" size="0.280"/>
  <object id="17" name="恐龙" color="绿色" shape="box" x="0.780" y="0.420" z="0.6700" size="0.090"/>
  <object id="18" name="悠悠球" color="红色" shape="sphere" x="0.830" y="0.480" z="0.6550" size="0.060"/>
  <object id="19" name="悠悠球" color="蓝色" shape="sphere" x="0.320" y="-0.470" z="0.6550" size="0.060"/>
</semantic_map>
