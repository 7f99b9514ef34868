<?xml version="1.0" encoding="utf-8"?>
<!-- 水果摊（中文属性值）: 大红苹果、小红苹果、大青苹果、两个小青苹果、两个黄梨、一个桃子，
     左右各一个篮子，后面一个箱子。左边篮子里有两个橙子，箱子里有一根香蕉，右边篮子是空的。
     Chinese attribute values: a reader canonicalises them through data/lexicon/concepts.json
     (苹果 = apple, 红色 = red, 篮子 = basket ...). Shapes are free words and are not canonicalised.
     Robot frame (REP 103): x forward, y left, z up; table top at z = 0.625. -->
<semantic_map frame="robot">
  <object id="1"  name="苹果" color="红色" shape="球形"   x="0.420" y="0.120"  z="0.670" size="0.090"/>
  <object id="2"  name="苹果" color="红色" shape="球形"   x="0.360" y="-0.020" z="0.658" size="0.065"/>
  <object id="3"  name="苹果" color="绿色" shape="球形"   x="0.540" y="0.040"  z="0.670" size="0.090"/>
  <object id="4"  name="苹果" color="绿色" shape="球形"   x="0.480" y="-0.140" z="0.658" size="0.065"/>
  <object id="5"  name="苹果" color="绿色" shape="球形"   x="0.620" y="-0.040" z="0.658" size="0.065"/>
  <object id="6"  name="梨"   color="黄色" shape="球形"   x="0.320" y="0.220"  z="0.668" size="0.085"/>
  <object id="7"  name="梨"   color="黄色" shape="球形"   x="0.600" y="0.150"  z="0.668" size="0.085"/>
  <object id="8"  name="桃子" color="粉色" shape="球形"   x="0.660" y="-0.200" z="0.663" size="0.075"/>
  <object id="9"  name="篮子" color="棕色" shape="方形"   x="0.400" y="0.440"  z="0.650" size="0.300"/>
  <object id="10" name="篮子" color="棕色" shape="方形"   x="0.400" y="-0.440" z="0.650" size="0.300"/>
  <object id="11" name="箱子" color="白色" shape="方形"   x="0.860" y="0.000"  z="0.680" size="0.280"/>
  <object id="12" name="橙子" color="橙色" shape="球形"   x="0.440" y="0.400"  z="0.665" size="0.080"/>
  <object id="13" name="橙子" color="橙色" shape="球形"   x="0.360" y="0.480"  z="0.665" size="0.080"/>
  <object id="14" name="香蕉" color="黄色" shape="圆柱形" x="0.860" y="0.030"  z="0.660" size="0.190"/>
</semantic_map>
