<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 24: 冰淇淋店 (Chinese values). Front row 5 甜筒 棕/粉/棕/棕/粉 (one size); row 2 挖球器 大银 6 / 小银 7 / 小红 8, 彩糖罐 粉/黄; row 3 勺子 白/白/粉, 黄华夫饼. TWO PINK 碗 in front, left (15) and right (16); 白托盘 back left (17) holding a 棕甜筒 19 and a 白勺子 20; 蓝盒子 back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="甜筒" color="棕色" shape="圆锥体" x="0.295" y="0.250" z="0.6850" size="0.120"/>
  <object id="2" name="甜筒" color="粉色" shape="圆锥体" x="0.295" y="0.125" z="0.6850" size="0.120"/>
  <object id="3" name="甜筒" color="棕色" shape="圆锥体" x="0.295" y="0.000" z="0.6850" size="0.120"/>
  <object id="4" name="甜筒" color="棕色" shape="圆锥体" x="0.295" y="-0.125" z="0.6850" size="0.120"/>
  <object id="5" name="甜筒" color="粉色" shape="圆锥体" x="0.295" y="-0.250" z="0.6850" size="0.120"/>
  <object id="6" name="挖球器" color="银色" shape="其他" x="0.450" y="0.250" z="0.7250" size="0.200"/>
  <object id="7" name="挖球器" color="银色" shape="其他" x="0.450" y="0.110" z="0.6950" size="0.140"/>
  <object id="8" name="挖球器" color="红色" shape="其他" x="0.450" y="-0.030" z="0.6950" size="0.140"/>
  <object id="9" name="彩糖罐" color="粉色" shape="圆柱体" x="0.450" y="-0.170" z="0.6750" size="0.100"/>
  <object id="10" name="彩糖罐" color="黄色" shape="圆柱体" x="0.450" y="-0.300" z="0.6750" size="0.100"/>
  <object id="11" name="勺子" color="白色" shape="其他" x="0.605" y="0.230" z="0.6850" size="0.120"/>
  <object id="12" name="勺子" color="白色" shape="其他" x="0.605" y="0.090" z="0.6850" size="0.120"/>
  <object id="13" name="勺子" color="粉色" shape="其他" x="0.605" y="-0.050" z="0.6850" size="0.120"/>
  <object id="14" name="华夫饼" color="黄色" shape="长方体" x="0.605" y="-0.200" z="0.6850" size="0.120"/>
  <object id="15" name="碗" color="粉色" shape="圆柱体" x="0.330" y="0.540" z="0.6500" size="0.240"/>
  <object id="16" name="碗" color="粉色" shape="圆柱体" x="0.330" y="-0.540" z="0.6500" size="0.240"/>
  <object id="17" name="托盘" color="白色" shape="长方体" x="0.770" y="0.400" z="0.6500" size="0.300"/>
  <object id="18" name="盒子" color="蓝色" shape="长方体" x="0.780" y="-0.410" z="0.6500" size="0.260"/>
  <object id="19" name="甜筒" color="棕色" shape="圆锥体" x="0.750" y="0.380" z="0.6850" size="0.120"/>
  <object id="20" name="勺子" color="白色" shape="其他" x="0.800" y="0.430" z="0.6850" size="0.120"/>
</semantic_map>
