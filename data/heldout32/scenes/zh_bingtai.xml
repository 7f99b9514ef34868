<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 32 (zh values): fish stall ice counter. 前排 4 鲫鱼 银/灰/银/银 (even; middle 银鲫鱼 = 3); 第二排 鱿鱼 大粉 5 / 小粉 6 / 小白 7, 银冰铲 8; 第三排 柠檬 黄 9 / 黄 10 / 绿 11, 红刮鳞器 12, 蓝冰袋 13. TWO BLUE BUCKETS 左前 (14, holding a 灰鲫鱼 18 and a 黄柠檬 19) and 右前 (15, empty); 白托盘 at the back (16, empty); 黄篮子 左后 (17) holding a 小白鱿鱼 20. -->
<semantic_map frame="robot">
  <object id="1" name="鲫鱼" color="银色" shape="box" x="0.300" y="0.240" z="0.6950" size="0.140"/>
  <object id="2" name="鲫鱼" color="灰色" shape="box" x="0.300" y="0.090" z="0.6950" size="0.140"/>
  <object id="3" name="鲫鱼" color="银色" shape="box" x="0.300" y="-0.060" z="0.6950" size="0.140"/>
  <object id="4" name="鲫鱼" color="银色" shape="box" x="0.300" y="-0.210" z="0.6950" size="0.140"/>
  <object id="5" name="鱿鱼" color="粉色" shape="box" x="0.465" y="0.250" z="0.7350" size="0.220"/>
  <object id="6" name="鱿鱼" color="粉色" shape="box" x="0.465" y="0.060" z="0.6950" size="0.140"/>
  <object id="7" name="鱿鱼" color="白色" shape="box" x="0.465" y="-0.100" z="0.6950" size="0.140"/>
  <object id="8" name="冰铲" color="银色" shape="box" x="0.465" y="-0.270" z="0.7150" size="0.180"/>
  <object id="9" name="柠檬" color="黄色" shape="sphere" x="0.615" y="0.250" z="0.6600" size="0.070"/>
  <object id="10" name="柠檬" color="黄色" shape="sphere" x="0.615" y="0.130" z="0.6600" size="0.070"/>
  <object id="11" name="柠檬" color="绿色" shape="sphere" x="0.615" y="0.010" z="0.6600" size="0.070"/>
  <object id="12" name="刮鳞器" color="红色" shape="box" x="0.615" y="-0.120" z="0.6850" size="0.120"/>
  <object id="13" name="冰袋" color="蓝色" shape="box" x="0.615" y="-0.260" z="0.6750" size="0.100"/>
  <object id="14" name="桶" color="蓝色" shape="cylinder" x="0.340" y="0.520" z="0.6500" size="0.260"/>
  <object id="15" name="桶" color="蓝色" shape="cylinder" x="0.340" y="-0.530" z="0.6500" size="0.260"/>
  <object id="16" name="托盘" color="白色" shape="box" x="0.790" y="-0.040" z="0.6500" size="0.300"/>
  <object id="17" name="篮子" color="黄色" shape="box" x="0.760" y="0.450" z="0.6500" size="0.280"/>
  <object id="18" name="鲫鱼" color="灰色" shape="box" x="0.320" y="0.500" z="0.6950" size="0.140"/>
  <object id="19" name="柠檬" color="黄色" shape="sphere" x="0.370" y="0.560" z="0.6600" size="0.070"/>
  <object id="20" name="鱿鱼" color="白色" shape="box" x="0.770" y="0.440" z="0.6950" size="0.140"/>
</semantic_map>
