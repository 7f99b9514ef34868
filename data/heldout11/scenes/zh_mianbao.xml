<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 11: 面包店柜台: 前排甜甜圈 粉/棕/粉/白; 第二排面包 棕大/棕小/白小; 第三排蛋挞 黄/黄, 棕羊角包, 绿蛋糕. 两个银托盘 左前(12) 右前(13); 棕篮子(左后, 里面有一个棕色小面包 15); 粉盒子(右后, 空). -->
<semantic_map frame="robot">
  <object id="1" name="甜甜圈" color="粉色" shape="圆柱" x="0.300" y="0.240" z="0.6700" size="0.090"/>
  <object id="2" name="甜甜圈" color="棕色" shape="圆柱" x="0.300" y="0.120" z="0.6700" size="0.090"/>
  <object id="3" name="甜甜圈" color="粉色" shape="圆柱" x="0.300" y="0.000" z="0.6700" size="0.090"/>
  <object id="4" name="甜甜圈" color="白色" shape="圆柱" x="0.300" y="-0.120" z="0.6700" size="0.090"/>
  <object id="5" name="面包" color="棕色" shape="方形" x="0.460" y="0.220" z="0.7350" size="0.220"/>
  <object id="6" name="面包" color="棕色" shape="方形" x="0.460" y="0.020" z="0.6950" size="0.140"/>
  <object id="7" name="面包" color="白色" shape="方形" x="0.460" y="-0.160" z="0.6950" size="0.140"/>
  <object id="8" name="蛋挞" color="黄色" shape="圆柱" x="0.620" y="0.200" z="0.6650" size="0.080"/>
  <object id="9" name="蛋挞" color="黄色" shape="圆柱" x="0.620" y="0.080" z="0.6650" size="0.080"/>
  <object id="10" name="羊角包" color="棕色" shape="方形" x="0.620" y="-0.060" z="0.7000" size="0.150"/>
  <object id="11" name="蛋糕" color="绿色" shape="圆柱" x="0.620" y="-0.240" z="0.7050" size="0.160"/>
  <object id="12" name="托盘" color="银色" shape="方形" x="0.330" y="0.580" z="0.6500" size="0.300"/>
  <object id="13" name="托盘" color="银色" shape="方形" x="0.330" y="-0.580" z="0.6500" size="0.300"/>
  <object id="14" name="篮子" color="棕色" shape="方形" x="0.800" y="0.320" z="0.6500" size="0.280"/>
  <object id="15" name="面包" color="棕色" shape="方形" x="0.800" y="0.330" z="0.6950" size="0.140"/>
  <object id="16" name="盒子" color="粉色" shape="方形" x="0.800" y="-0.300" z="0.6500" size="0.220"/>
</semantic_map>
