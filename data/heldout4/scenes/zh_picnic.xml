<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="苹果" color="红色" shape="sphere" x="0.330" y="0.220" z="0.657" size="0.065"/>
  <object id="2" name="苹果" color="红色" shape="sphere" x="0.330" y="0.090" z="0.657" size="0.065"/>
  <object id="3" name="番茄" color="红色" shape="sphere" x="0.330" y="-0.040" z="0.657" size="0.065"/>
  <object id="4" name="番茄" color="红色" shape="sphere" x="0.330" y="-0.170" z="0.672" size="0.095"/>
  <object id="5" name="梨" color="黄色" shape="sphere" x="0.480" y="0.200" z="0.667" size="0.085"/>
  <object id="6" name="梨" color="绿色" shape="sphere" x="0.480" y="0.060" z="0.667" size="0.085"/>
  <object id="7" name="梨" color="绿色" shape="sphere" x="0.480" y="-0.080" z="0.667" size="0.085"/>
  <object id="8" name="苹果" color="绿色" shape="sphere" x="0.620" y="0.120" z="0.670" size="0.090"/>
  <object id="9" name="猕猴桃" color="棕色" shape="sphere" x="0.620" y="-0.100" z="0.655" size="0.060"/>
  <object id="10" name="篮子" color="红色" shape="box" x="0.400" y="0.480" z="0.650" size="0.280"/>
  <object id="11" name="篮子" color="绿色" shape="box" x="0.460" y="-0.470" z="0.650" size="0.280"/>
  <object id="12" name="碗" color="白色" shape="cylinder" x="0.780" y="0.000" z="0.650" size="0.220"/>
  <object id="13" name="猕猴桃" color="棕色" shape="sphere" x="0.410" y="0.500" z="0.655" size="0.060"/>
  <object id="14" name="苹果" color="红色" shape="sphere" x="0.470" y="-0.480" z="0.657" size="0.065"/>
</semantic_map>
