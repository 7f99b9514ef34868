<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="梨" color="黄色" shape="球形" x="0.300" y="0.230" z="0.6700" size="0.090"/>
  <object id="2" name="梨" color="绿色" shape="球形" x="0.300" y="0.090" z="0.6700" size="0.090"/>
  <object id="3" name="梨" color="黄色" shape="球形" x="0.300" y="-0.010" z="0.6700" size="0.090"/>
  <object id="4" name="大蒜" color="白色" shape="球形" x="0.300" y="-0.220" z="0.6500" size="0.050"/>
  <object id="5" name="芒果" color="黄色" shape="椭球" x="0.450" y="0.240" z="0.6850" size="0.120"/>
  <object id="6" name="芒果" color="黄色" shape="椭球" x="0.450" y="0.100" z="0.6675" size="0.085"/>
  <object id="7" name="芒果" color="绿色" shape="椭球" x="0.450" y="-0.040" z="0.6675" size="0.085"/>
  <object id="8" name="杏" color="橙色" shape="球形" x="0.450" y="-0.160" z="0.6500" size="0.050"/>
  <object id="9" name="杏" color="橙色" shape="球形" x="0.450" y="-0.280" z="0.6500" size="0.050"/>
  <object id="10" name="柚子" color="黄色" shape="球形" x="0.620" y="0.200" z="0.6950" size="0.140"/>
  <object id="11" name="椰子" color="棕色" shape="球形" x="0.620" y="0.000" z="0.7000" size="0.150"/>
  <object id="12" name="土豆" color="棕色" shape="球形" x="0.620" y="-0.180" z="0.6800" size="0.110"/>
  <object id="13" name="土豆" color="棕色" shape="球形" x="0.620" y="-0.320" z="0.6600" size="0.070"/>
  <object id="14" name="橙子" color="橙色" shape="球形" x="0.760" y="-0.100" z="0.6650" size="0.080"/>
  <object id="15" name="黄瓜" color="绿色" shape="圆柱" x="0.400" y="-0.580" z="0.7250" size="0.200"/>
  <object id="16" name="桶" color="蓝色" shape="圆柱" x="0.380" y="0.600" z="0.6500" size="0.260"/>
  <object id="17" name="篮子" color="棕色" shape="箱形" x="0.380" y="-0.600" z="0.6500" size="0.260"/>
  <object id="18" name="碗" color="白色" shape="圆柱" x="0.800" y="0.250" z="0.6500" size="0.220"/>
  <object id="19" name="杏" color="橙色" shape="球形" x="0.800" y="0.260" z="0.6500" size="0.050"/>
</semantic_map>
