<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="橙子" color="橙色" shape="sphere" x="0.340" y="0.180" z="0.667" size="0.085"/>
  <object id="2" name="橙子" color="橙色" shape="sphere" x="0.340" y="0.040" z="0.657" size="0.065"/>
  <object id="3" name="橙子" color="绿色" shape="sphere" x="0.340" y="-0.100" z="0.657" size="0.065"/>
  <object id="4" name="球" color="橙色" shape="sphere" x="0.480" y="0.150" z="0.660" size="0.070"/>
  <object id="5" name="柠檬" color="黄色" shape="sphere" x="0.480" y="0.000" z="0.660" size="0.070"/>
  <object id="6" name="柠檬" color="黄色" shape="sphere" x="0.480" y="-0.150" z="0.660" size="0.070"/>
  <object id="7" name="香蕉" color="绿色" shape="cylinder" x="0.620" y="0.160" z="0.715" size="0.180"/>
  <object id="8" name="香蕉" color="黄色" shape="cylinder" x="0.620" y="-0.050" z="0.715" size="0.180"/>
  <object id="9" name="李子" color="紫色" shape="sphere" x="0.300" y="-0.250" z="0.652" size="0.055"/>
  <object id="10" name="篮子" color="橙色" shape="box" x="0.420" y="0.470" z="0.650" size="0.280"/>
  <object id="11" name="托盘" color="黑色" shape="box" x="0.400" y="-0.470" z="0.650" size="0.300"/>
  <object id="12" name="箱子" color="棕色" shape="box" x="0.780" y="0.050" z="0.650" size="0.240"/>
  <object id="13" name="李子" color="紫色" shape="sphere" x="0.430" y="0.480" z="0.652" size="0.055"/>
  <object id="14" name="香蕉" color="黄色" shape="cylinder" x="0.790" y="0.080" z="0.715" size="0.180"/>
</semantic_map>
