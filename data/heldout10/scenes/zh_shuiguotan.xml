<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="山竹" color="紫色" shape="球形" x="0.300" y="0.220" z="0.657" size="0.065"/>
  <object id="2" name="山竹" color="紫色" shape="球形" x="0.300" y="0.120" z="0.657" size="0.065"/>
  <object id="3" name="山竹" color="绿色" shape="球形" x="0.300" y="0.020" z="0.657" size="0.065"/>
  <object id="4" name="山竹" color="紫色" shape="球形" x="0.300" y="-0.080" z="0.657" size="0.065"/>
  <object id="5" name="山竹" color="紫色" shape="球形" x="0.300" y="-0.180" z="0.657" size="0.065"/>
  <object id="6" name="菠萝" color="黄色" shape="圆柱形" x="0.450" y="0.220" z="0.725" size="0.200"/>
  <object id="7" name="菠萝" color="黄色" shape="圆柱形" x="0.450" y="0.050" z="0.695" size="0.140"/>
  <object id="8" name="石榴" color="红色" shape="球形" x="0.450" y="-0.100" z="0.670" size="0.090"/>
  <object id="9" name="石榴" color="红色" shape="球形" x="0.450" y="-0.200" z="0.670" size="0.090"/>
  <object id="10" name="火龙果" color="红色" shape="球形" x="0.600" y="0.150" z="0.685" size="0.120"/>
  <object id="11" name="火龙果" color="黄色" shape="球形" x="0.600" y="0.030" z="0.680" size="0.110"/>
  <object id="12" name="西瓜" color="绿色" shape="球形" x="0.600" y="-0.150" z="0.750" size="0.250"/>
  <object id="13" name="篮子" color="红色" shape="长方体" x="0.360" y="-0.380" z="0.650" size="0.260"/>
  <object id="14" name="篮子" color="黄色" shape="长方体" x="0.720" y="0.360" z="0.650" size="0.260"/>
  <object id="15" name="托盘" color="白色" shape="长方体" x="0.760" y="-0.300" z="0.650" size="0.240"/>
  <object id="16" name="山竹" color="紫色" shape="球形" x="0.750" y="-0.300" z="0.657" size="0.065"/>
  <object id="17" name="石榴" color="红色" shape="球形" x="0.780" y="-0.280" z="0.670" size="0.090"/>
</semantic_map>
