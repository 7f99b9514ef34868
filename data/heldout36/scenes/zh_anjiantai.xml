<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 36: 机场安检托盘台 (Chinese values). Front row 5 护照 红/蓝/绿/红/红; row 2 钱包 大黑 6 / 小黑 7 / 小棕 8, 银手表 9; row 3 充电宝 白 10 / 黑 11, 红打火机 12, 黑墨镜 13. 蓝盒子 front left (14) holding a 红护照 18 and a 银手表 19; 红垃圾桶 front right (15); TWO GREY 托盘 at the back, left (16, holding a 黑皮带 20) and right (17). -->
<semantic_map frame="robot">
  <object id="1" name="护照" color="红色" shape="长方体" x="0.300" y="0.240" z="0.6900" size="0.130"/>
  <object id="2" name="护照" color="蓝色" shape="长方体" x="0.300" y="0.100" z="0.6900" size="0.130"/>
  <object id="3" name="护照" color="绿色" shape="长方体" x="0.300" y="-0.040" z="0.6900" size="0.130"/>
  <object id="4" name="护照" color="红色" shape="长方体" x="0.300" y="-0.180" z="0.6900" size="0.130"/>
  <object id="5" name="护照" color="红色" shape="长方体" x="0.300" y="-0.320" z="0.6900" size="0.130"/>
  <object id="6" name="钱包" color="黑色" shape="长方体" x="0.460" y="0.240" z="0.7250" size="0.200"/>
  <object id="7" name="钱包" color="黑色" shape="长方体" x="0.460" y="0.080" z="0.6850" size="0.120"/>
  <object id="8" name="钱包" color="棕色" shape="长方体" x="0.460" y="-0.080" z="0.6850" size="0.120"/>
  <object id="9" name="手表" color="银色" shape="圆柱体" x="0.460" y="-0.240" z="0.6650" size="0.080"/>
  <object id="10" name="充电宝" color="白色" shape="长方体" x="0.620" y="0.200" z="0.6950" size="0.140"/>
  <object id="11" name="充电宝" color="黑色" shape="长方体" x="0.620" y="0.040" z="0.6950" size="0.140"/>
  <object id="12" name="打火机" color="红色" shape="长方体" x="0.620" y="-0.120" z="0.6600" size="0.070"/>
  <object id="13" name="墨镜" color="黑色" shape="长方体" x="0.620" y="-0.290" z="0.7000" size="0.150"/>
  <object id="14" name="盒子" color="蓝色" shape="长方体" x="0.320" y="0.530" z="0.6500" size="0.260"/>
  <object id="15" name="垃圾桶" color="红色" shape="圆柱体" x="0.330" y="-0.560" z="0.6500" size="0.240"/>
  <object id="16" name="托盘" color="灰色" shape="长方体" x="0.820" y="0.300" z="0.6500" size="0.300"/>
  <object id="17" name="托盘" color="灰色" shape="长方体" x="0.820" y="-0.300" z="0.6500" size="0.300"/>
  <object id="18" name="护照" color="红色" shape="长方体" x="0.300" y="0.510" z="0.6900" size="0.130"/>
  <object id="19" name="手表" color="银色" shape="圆柱体" x="0.350" y="0.560" z="0.6650" size="0.080"/>
  <object id="20" name="皮带" color="黑色" shape="圆柱体" x="0.820" y="0.330" z="0.6850" size="0.120"/>
</semantic_map>
