<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out set 2: a toy table with Chinese attribute values. Robot frame (REP 103). Blocks: small red (1, 2), small blue (3), big blue (4), big yellow (5), small green in the box (15). Balls (one size): red (6), green (7, 8), blue in the basket (14). Cars (one size): yellow (9), blue (10). Box on the left (11), basket on the right (12), tray at the back left (13). -->
<semantic_map frame="robot">
  <object id="1" name="积木" color="红色" shape="立方体" x="0.300" y="0.100" z="0.650" size="0.050"/>
  <object id="2" name="积木" color="红色" shape="立方体" x="0.450" y="0.220" z="0.650" size="0.050"/>
  <object id="3" name="积木" color="蓝色" shape="立方体" x="0.380" y="-0.020" z="0.650" size="0.050"/>
  <object id="4" name="积木" color="蓝色" shape="立方体" x="0.550" y="0.050" z="0.665" size="0.080"/>
  <object id="5" name="积木" color="黄色" shape="立方体" x="0.250" y="-0.150" z="0.665" size="0.080"/>
  <object id="6" name="球" color="红色" shape="球体" x="0.500" y="-0.120" z="0.660" size="0.070"/>
  <object id="7" name="球" color="绿色" shape="球体" x="0.620" y="-0.250" z="0.660" size="0.070"/>
  <object id="8" name="球" color="绿色" shape="球体" x="0.350" y="-0.300" z="0.660" size="0.070"/>
  <object id="9" name="汽车" color="黄色" shape="长方体" x="0.650" y="0.180" z="0.685" size="0.120"/>
  <object id="10" name="汽车" color="蓝色" shape="长方体" x="0.700" y="-0.050" z="0.685" size="0.120"/>
  <object id="11" name="箱子" color="白色" shape="长方体" x="0.400" y="0.450" z="0.700" size="0.300"/>
  <object id="12" name="篮子" color="棕色" shape="长方体" x="0.400" y="-0.500" z="0.690" size="0.300"/>
  <object id="13" name="托盘" color="黑色" shape="长方体" x="0.850" y="0.200" z="0.640" size="0.250"/>
  <object id="14" name="球" color="蓝色" shape="球体" x="0.420" y="-0.500" z="0.675" size="0.070"/>
  <object id="15" name="积木" color="绿色" shape="立方体" x="0.400" y="0.440" z="0.665" size="0.050"/>
</semantic_map>
