<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 23: 五金铺柜台 (Chinese values). Front row 5 螺母 银/银/黑/银/黄; row 2 挂锁 大红 6 / 小红 7 / 小黑 8, 银螺栓 9; row 3 合页 银 10 / 黑 11, 垫圈 黑 12 / 银 13. TWO GREY 托盘 on the left at the same y, front 14 and back 15 (a 银螺母 18 and a 银合页 19 inside); 绿桶 front right 16; 红盒子 back right 17 (a 小红挂锁 20 inside). -->
<semantic_map frame="robot">
  <object id="1" name="螺母" color="银色" shape="cylinder" x="0.300" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="螺母" color="银色" shape="cylinder" x="0.300" y="0.125" z="0.6450" size="0.040"/>
  <object id="3" name="螺母" color="黑色" shape="cylinder" x="0.300" y="0.000" z="0.6450" size="0.040"/>
  <object id="4" name="螺母" color="银色" shape="cylinder" x="0.300" y="-0.125" z="0.6450" size="0.040"/>
  <object id="5" name="螺母" color="黄色" shape="cylinder" x="0.300" y="-0.250" z="0.6450" size="0.040"/>
  <object id="6" name="挂锁" color="红色" shape="box" x="0.440" y="0.230" z="0.6750" size="0.100"/>
  <object id="7" name="挂锁" color="红色" shape="box" x="0.440" y="0.090" z="0.6550" size="0.060"/>
  <object id="8" name="挂锁" color="黑色" shape="box" x="0.440" y="-0.040" z="0.6550" size="0.060"/>
  <object id="9" name="螺栓" color="银色" shape="cylinder" x="0.440" y="-0.180" z="0.6700" size="0.090"/>
  <object id="10" name="合页" color="银色" shape="box" x="0.590" y="0.170" z="0.6750" size="0.100"/>
  <object id="11" name="合页" color="黑色" shape="box" x="0.590" y="0.020" z="0.6750" size="0.100"/>
  <object id="12" name="垫圈" color="黑色" shape="cylinder" x="0.590" y="-0.120" z="0.6450" size="0.040"/>
  <object id="13" name="垫圈" color="银色" shape="cylinder" x="0.590" y="-0.230" z="0.6450" size="0.040"/>
  <object id="14" name="托盘" color="灰色" shape="box" x="0.340" y="0.500" z="0.6500" size="0.280"/>
  <object id="15" name="托盘" color="灰色" shape="box" x="0.790" y="0.500" z="0.6500" size="0.280"/>
  <object id="16" name="桶" color="绿色" shape="cylinder" x="0.350" y="-0.560" z="0.6500" size="0.240"/>
  <object id="17" name="盒子" color="红色" shape="box" x="0.790" y="-0.420" z="0.6500" size="0.260"/>
  <object id="18" name="螺母" color="银色" shape="cylinder" x="0.780" y="0.520" z="0.6450" size="0.040"/>
  <object id="19" name="合页" color="银色" shape="box" x="0.810" y="0.480" z="0.6750" size="0.100"/>
  <object id="20" name="挂锁" color="红色" shape="box" x="0.790" y="-0.410" z="0.6550" size="0.060"/>
</semantic_map>
