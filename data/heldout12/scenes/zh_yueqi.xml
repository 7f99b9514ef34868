<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 12: 乐器室 (zh values): front row 5 拨片 红/黄/红/黑/红; row 2 口琴 银大/银小/蓝小 + 绿笛子; row 3 红铃鼓, 黄沙锤 x2. 黑盒子 (left) holds a 红拨片 (16) and a 黄沙锤 (17); TWO 篮子 on the right: 红 (front, 14) and 蓝 (back, 15). -->
<semantic_map frame="robot">
  <object id="1" name="拨片" color="红" shape="box" x="0.300" y="0.240" z="0.6450" size="0.040"/>
  <object id="2" name="拨片" color="黄" shape="box" x="0.300" y="0.120" z="0.6450" size="0.040"/>
  <object id="3" name="拨片" color="红" shape="box" x="0.300" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="拨片" color="黑" shape="box" x="0.300" y="-0.120" z="0.6450" size="0.040"/>
  <object id="5" name="拨片" color="红" shape="box" x="0.300" y="-0.240" z="0.6450" size="0.040"/>
  <object id="6" name="口琴" color="银" shape="box" x="0.450" y="0.220" z="0.7000" size="0.150"/>
  <object id="7" name="口琴" color="银" shape="box" x="0.450" y="0.080" z="0.6750" size="0.100"/>
  <object id="8" name="口琴" color="蓝" shape="box" x="0.450" y="-0.060" z="0.6750" size="0.100"/>
  <object id="9" name="笛子" color="绿" shape="cylinder" x="0.450" y="-0.220" z="0.7750" size="0.300"/>
  <object id="10" name="铃鼓" color="红" shape="cylinder" x="0.620" y="0.160" z="0.7250" size="0.200"/>
  <object id="11" name="沙锤" color="黄" shape="sphere" x="0.620" y="0.000" z="0.7000" size="0.150"/>
  <object id="12" name="沙锤" color="黄" shape="sphere" x="0.620" y="-0.150" z="0.7000" size="0.150"/>
  <object id="13" name="盒子" color="黑" shape="box" x="0.370" y="0.595" z="0.6500" size="0.260"/>
  <object id="14" name="篮子" color="红" shape="box" x="0.330" y="-0.570" z="0.6500" size="0.280"/>
  <object id="15" name="篮子" color="蓝" shape="box" x="0.780" y="-0.480" z="0.6500" size="0.280"/>
  <object id="16" name="拨片" color="红" shape="box" x="0.360" y="0.615" z="0.6450" size="0.040"/>
  <object id="17" name="沙锤" color="黄" shape="sphere" x="0.390" y="0.575" z="0.7000" size="0.150"/>
</semantic_map>
