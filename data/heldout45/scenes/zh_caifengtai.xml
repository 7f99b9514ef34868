<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 45: 裁缝台 (Chinese values). 前排 6 个扣子 红/白/红/黑/红/白 (even; 红 1,3,5 middle 3); 第二排 线轴 大蓝 7 / 小蓝 8 / 小黄 9, 红针插 10, 银锥子 11; 第三排 布头 蓝 12 / 白 13 / 蓝 14, 黑剪刀 15. TWO RED 盒子 at the front, left (16) and right (17), same x; 蓝篮子 back left (18) holding a 红扣子 20 and a 小蓝线轴 21; 黄托盘 back right (19), empty. -->
<semantic_map frame="robot">
  <object id="1" name="扣子" color="红色" shape="圆柱体" x="0.295" y="0.275" z="0.6400" size="0.030"/>
  <object id="2" name="扣子" color="白色" shape="圆柱体" x="0.295" y="0.165" z="0.6400" size="0.030"/>
  <object id="3" name="扣子" color="红色" shape="圆柱体" x="0.295" y="0.055" z="0.6400" size="0.030"/>
  <object id="4" name="扣子" color="黑色" shape="圆柱体" x="0.295" y="-0.055" z="0.6400" size="0.030"/>
  <object id="5" name="扣子" color="红色" shape="圆柱体" x="0.295" y="-0.165" z="0.6400" size="0.030"/>
  <object id="6" name="扣子" color="白色" shape="圆柱体" x="0.295" y="-0.275" z="0.6400" size="0.030"/>
  <object id="7" name="线轴" color="蓝色" shape="圆柱体" x="0.445" y="0.230" z="0.6650" size="0.080"/>
  <object id="8" name="线轴" color="蓝色" shape="圆柱体" x="0.445" y="0.100" z="0.6500" size="0.050"/>
  <object id="9" name="线轴" color="黄色" shape="圆柱体" x="0.445" y="-0.020" z="0.6500" size="0.050"/>
  <object id="10" name="针插" color="红色" shape="球体" x="0.445" y="-0.150" z="0.6700" size="0.090"/>
  <object id="11" name="锥子" color="银色" shape="圆柱体" x="0.445" y="-0.280" z="0.6750" size="0.100"/>
  <object id="12" name="布头" color="蓝色" shape="长方体" x="0.600" y="0.200" z="0.6900" size="0.130"/>
  <object id="13" name="布头" color="白色" shape="长方体" x="0.600" y="0.040" z="0.6900" size="0.130"/>
  <object id="14" name="布头" color="蓝色" shape="长方体" x="0.600" y="-0.120" z="0.6900" size="0.130"/>
  <object id="15" name="剪刀" color="黑色" shape="长方体" x="0.600" y="-0.290" z="0.7200" size="0.190"/>
  <object id="16" name="盒子" color="红色" shape="长方体" x="0.330" y="0.520" z="0.6500" size="0.240"/>
  <object id="17" name="盒子" color="红色" shape="长方体" x="0.330" y="-0.520" z="0.6500" size="0.240"/>
  <object id="18" name="篮子" color="蓝色" shape="长方体" x="0.790" y="0.250" z="0.6500" size="0.260"/>
  <object id="19" name="托盘" color="黄色" shape="长方体" x="0.770" y="-0.395" z="0.6500" size="0.260"/>
  <object id="20" name="扣子" color="红色" shape="圆柱体" x="0.775" y="0.270" z="0.6400" size="0.030"/>
  <object id="21" name="线轴" color="蓝色" shape="圆柱体" x="0.810" y="0.220" z="0.6500" size="0.050"/>
</semantic_map>
