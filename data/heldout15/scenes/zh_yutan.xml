<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="虾" color="粉色" shape="圆柱" x="0.310" y="0.190" z="0.665" size="0.080"/>
  <object id="2" name="虾" color="粉色" shape="圆柱" x="0.310" y="0.070" z="0.665" size="0.080"/>
  <object id="3" name="虾" color="灰色" shape="圆柱" x="0.310" y="-0.050" z="0.665" size="0.080"/>
  <object id="4" name="柠檬" color="黄色" shape="球形" x="0.310" y="-0.170" z="0.662" size="0.075"/>
  <object id="5" name="青口" color="黑色" shape="圆柱" x="0.310" y="-0.290" z="0.660" size="0.070"/>
  <object id="6" name="黄鱼" color="黄色" shape="圆柱" x="0.460" y="0.200" z="0.735" size="0.220"/>
  <object id="7" name="黄鱼" color="黄色" shape="圆柱" x="0.460" y="0.000" z="0.700" size="0.150"/>
  <object id="8" name="带鱼" color="银色" shape="圆柱" x="0.460" y="-0.220" z="0.755" size="0.260"/>
  <object id="9" name="扇贝" color="白色" shape="圆柱" x="0.610" y="0.150" z="0.660" size="0.070"/>
  <object id="10" name="扇贝" color="白色" shape="圆柱" x="0.610" y="0.030" z="0.660" size="0.070"/>
  <object id="11" name="扇贝" color="白色" shape="圆柱" x="0.610" y="-0.090" z="0.660" size="0.070"/>
  <object id="12" name="墨鱼" color="白色" shape="圆柱" x="0.610" y="-0.230" z="0.700" size="0.150"/>
  <object id="13" name="桶" color="蓝色" shape="圆柱" x="0.420" y="0.480" z="0.650" size="0.260"/>
  <object id="14" name="桶" color="红色" shape="圆柱" x="0.420" y="-0.490" z="0.650" size="0.260"/>
  <object id="15" name="箱子" color="白色" shape="长方体" x="0.790" y="0.020" z="0.650" size="0.280"/>
  <object id="16" name="虾" color="粉色" shape="圆柱" x="0.780" y="0.050" z="0.665" size="0.080"/>
  <object id="17" name="青口" color="黑色" shape="圆柱" x="0.810" y="-0.040" z="0.660" size="0.070"/>
</semantic_map>
