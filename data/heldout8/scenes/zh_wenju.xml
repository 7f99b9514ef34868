<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="圆柱" x="0.300" y="0.200" z="0.7100" size="0.170"/>
  <object id="2" name="铅笔" color="蓝色" shape="圆柱" x="0.300" y="0.050" z="0.7100" size="0.170"/>
  <object id="3" name="铅笔" color="红色" shape="圆柱" x="0.300" y="-0.100" z="0.7100" size="0.170"/>
  <object id="4" name="尺子" color="白色" shape="长方体" x="0.300" y="-0.260" z="0.7150" size="0.180"/>
  <object id="5" name="橡皮" color="白色" shape="长方体" x="0.450" y="0.220" z="0.6550" size="0.060"/>
  <object id="6" name="橡皮" color="白色" shape="长方体" x="0.450" y="0.080" z="0.6450" size="0.040"/>
  <object id="7" name="橡皮" color="粉色" shape="长方体" x="0.450" y="-0.060" z="0.6450" size="0.040"/>
  <object id="8" name="剪刀" color="红色" shape="长方体" x="0.450" y="-0.220" z="0.6950" size="0.140"/>
  <object id="9" name="订书机" color="黑色" shape="长方体" x="0.620" y="0.150" z="0.7000" size="0.150"/>
  <object id="10" name="笔记本" color="绿色" shape="长方体" x="0.620" y="-0.100" z="0.7250" size="0.200"/>
  <object id="11" name="铅笔" color="黄色" shape="圆柱" x="0.380" y="0.570" z="0.7100" size="0.170"/>
  <object id="12" name="盒子" color="黄色" shape="箱形" x="0.360" y="0.580" z="0.6500" size="0.260"/>
  <object id="13" name="篮子" color="蓝色" shape="箱形" x="0.360" y="-0.580" z="0.6500" size="0.260"/>
  <object id="14" name="托盘" color="黑色" shape="箱形" x="0.820" y="0.000" z="0.6500" size="0.240"/>
</semantic_map>
