<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="订书机" color="红色" shape="长方体" x="0.300" y="0.200" z="0.700" size="0.150"/>
  <object id="2" name="订书机" color="黑色" shape="长方体" x="0.300" y="0.060" z="0.700" size="0.150"/>
  <object id="3" name="订书机" color="红色" shape="长方体" x="0.300" y="-0.080" z="0.700" size="0.150"/>
  <object id="4" name="便利贴" color="黄色" shape="长方体" x="0.300" y="-0.200" z="0.663" size="0.076"/>
  <object id="5" name="杯子" color="白色" shape="圆柱体" x="0.440" y="0.230" z="0.685" size="0.120"/>
  <object id="6" name="杯子" color="白色" shape="圆柱体" x="0.440" y="0.110" z="0.667" size="0.085"/>
  <object id="7" name="杯子" color="蓝色" shape="圆柱体" x="0.440" y="-0.010" z="0.667" size="0.085"/>
  <object id="8" name="便利贴" color="粉色" shape="长方体" x="0.440" y="-0.130" z="0.663" size="0.076"/>
  <object id="9" name="便利贴" color="黄色" shape="长方体" x="0.440" y="-0.240" z="0.663" size="0.076"/>
  <object id="10" name="笔" color="蓝色" shape="圆柱体" x="0.580" y="0.200" z="0.695" size="0.140"/>
  <object id="11" name="笔" color="黑色" shape="圆柱体" x="0.580" y="0.080" z="0.695" size="0.140"/>
  <object id="12" name="笔" color="红色" shape="圆柱体" x="0.580" y="-0.040" z="0.695" size="0.140"/>
  <object id="13" name="胶带" color="白色" shape="圆柱体" x="0.580" y="-0.160" z="0.665" size="0.080"/>
  <object id="14" name="托盘" color="黑色" shape="长方体" x="0.380" y="0.470" z="0.650" size="0.280"/>
  <object id="15" name="托盘" color="黑色" shape="长方体" x="0.380" y="-0.480" z="0.650" size="0.280"/>
  <object id="16" name="盒子" color="白色" shape="长方体" x="0.780" y="0.050" z="0.650" size="0.240"/>
  <object id="17" name="笔" color="红色" shape="圆柱体" x="0.390" y="0.480" z="0.695" size="0.140"/>
  <object id="18" name="便利贴" color="黄色" shape="长方体" x="0.790" y="0.040" z="0.663" size="0.076"/>
</semantic_map>
