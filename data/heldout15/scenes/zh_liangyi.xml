<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="袜子" color="白色" shape="长方体" x="0.300" y="0.200" z="0.680" size="0.110"/>
  <object id="2" name="袜子" color="白色" shape="长方体" x="0.300" y="0.080" z="0.680" size="0.110"/>
  <object id="3" name="袜子" color="灰色" shape="长方体" x="0.300" y="-0.040" z="0.680" size="0.110"/>
  <object id="4" name="袜子" color="白色" shape="长方体" x="0.300" y="-0.160" z="0.680" size="0.110"/>
  <object id="5" name="袜子" color="黑色" shape="长方体" x="0.300" y="-0.280" z="0.680" size="0.110"/>
  <object id="6" name="毛巾" color="蓝色" shape="长方体" x="0.450" y="0.180" z="0.755" size="0.260"/>
  <object id="7" name="毛巾" color="蓝色" shape="长方体" x="0.450" y="-0.030" z="0.705" size="0.160"/>
  <object id="8" name="毛巾" color="粉色" shape="长方体" x="0.450" y="-0.220" z="0.705" size="0.160"/>
  <object id="9" name="夹子" color="红色" shape="长方体" x="0.600" y="0.160" z="0.655" size="0.060"/>
  <object id="10" name="夹子" color="绿色" shape="长方体" x="0.600" y="0.060" z="0.655" size="0.060"/>
  <object id="11" name="夹子" color="红色" shape="长方体" x="0.600" y="-0.040" z="0.655" size="0.060"/>
  <object id="12" name="夹子" color="绿色" shape="长方体" x="0.600" y="-0.140" z="0.655" size="0.060"/>
  <object id="13" name="衣架" color="黑色" shape="长方体" x="0.630" y="-0.290" z="0.765" size="0.280"/>
  <object id="14" name="篮子" color="白色" shape="长方体" x="0.400" y="0.490" z="0.650" size="0.300"/>
  <object id="15" name="篮子" color="蓝色" shape="长方体" x="0.380" y="-0.530" z="0.650" size="0.280"/>
  <object id="16" name="桶" color="绿色" shape="圆柱" x="0.790" y="0.060" z="0.650" size="0.260"/>
  <object id="17" name="袜子" color="黑色" shape="长方体" x="0.780" y="0.080" z="0.680" size="0.110"/>
  <object id="18" name="夹子" color="红色" shape="长方体" x="0.810" y="0.010" z="0.655" size="0.060"/>
</semantic_map>
