<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="种子包" color="红色" shape="长方体" x="0.300" y="0.210" z="0.675" size="0.100"/>
  <object id="2" name="种子包" color="绿色" shape="长方体" x="0.300" y="0.100" z="0.675" size="0.100"/>
  <object id="3" name="种子包" color="红色" shape="长方体" x="0.300" y="-0.010" z="0.675" size="0.100"/>
  <object id="4" name="种子包" color="黄色" shape="长方体" x="0.300" y="-0.120" z="0.675" size="0.100"/>
  <object id="5" name="铲子" color="绿色" shape="其他" x="0.450" y="0.220" z="0.765" size="0.280"/>
  <object id="6" name="铲子" color="绿色" shape="其他" x="0.450" y="0.080" z="0.725" size="0.200"/>
  <object id="7" name="铲子" color="红色" shape="其他" x="0.450" y="-0.060" z="0.725" size="0.200"/>
  <object id="8" name="手套" color="黄色" shape="其他" x="0.450" y="-0.190" z="0.725" size="0.200"/>
  <object id="9" name="花盆" color="橙色" shape="圆柱体" x="0.600" y="0.200" z="0.705" size="0.160"/>
  <object id="10" name="花盆" color="橙色" shape="圆柱体" x="0.600" y="0.060" z="0.675" size="0.100"/>
  <object id="11" name="花盆" color="白色" shape="圆柱体" x="0.600" y="-0.070" z="0.675" size="0.100"/>
  <object id="12" name="洒水壶" color="绿色" shape="其他" x="0.600" y="-0.200" z="0.775" size="0.300"/>
  <object id="13" name="桶" color="蓝色" shape="圆柱体" x="0.380" y="0.480" z="0.650" size="0.260"/>
  <object id="14" name="篮子" color="棕色" shape="长方体" x="0.380" y="-0.420" z="0.650" size="0.280"/>
  <object id="15" name="篮子" color="绿色" shape="长方体" x="0.760" y="-0.420" z="0.650" size="0.280"/>
  <object id="16" name="手套" color="绿色" shape="其他" x="0.390" y="0.490" z="0.715" size="0.180"/>
  <object id="17" name="种子包" color="绿色" shape="长方体" x="0.770" y="-0.410" z="0.675" size="0.100"/>
</semantic_map>
