<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="菠萝包" color="黄色" shape="sphere" x="0.310" y="0.220" z="0.680" size="0.110"/>
  <object id="2" name="菠萝包" color="黄色" shape="sphere" x="0.310" y="0.080" z="0.665" size="0.080"/>
  <object id="3" name="菠萝包" color="黄色" shape="sphere" x="0.310" y="-0.060" z="0.665" size="0.080"/>
  <object id="4" name="叉烧包" color="白色" shape="sphere" x="0.310" y="-0.200" z="0.665" size="0.080"/>
  <object id="5" name="叉烧包" color="白色" shape="sphere" x="0.450" y="0.180" z="0.665" size="0.080"/>
  <object id="6" name="老婆饼" color="黄色" shape="cylinder" x="0.450" y="0.040" z="0.670" size="0.090"/>
  <object id="7" name="老婆饼" color="黄色" shape="cylinder" x="0.450" y="-0.100" z="0.670" size="0.090"/>
  <object id="8" name="椰挞" color="白色" shape="cylinder" x="0.450" y="-0.240" z="0.660" size="0.070"/>
  <object id="9" name="蛋卷" color="黄色" shape="cylinder" x="0.590" y="0.150" z="0.685" size="0.120"/>
  <object id="10" name="马拉糕" color="棕色" shape="box" x="0.590" y="0.000" z="0.675" size="0.100"/>
  <object id="11" name="月饼" color="棕色" shape="cylinder" x="0.590" y="-0.150" z="0.665" size="0.080"/>
  <object id="12" name="盒子" color="白色" shape="box" x="0.400" y="0.470" z="0.650" size="0.260"/>
  <object id="13" name="篮子" color="棕色" shape="box" x="0.400" y="-0.470" z="0.650" size="0.280"/>
  <object id="14" name="托盘" color="白色" shape="box" x="0.790" y="0.050" z="0.650" size="0.300"/>
  <object id="15" name="叉烧包" color="白色" shape="sphere" x="0.780" y="0.090" z="0.665" size="0.080"/>
  <object id="16" name="蛋卷" color="黄色" shape="cylinder" x="0.800" y="-0.010" z="0.685" size="0.120"/>
</semantic_map>
