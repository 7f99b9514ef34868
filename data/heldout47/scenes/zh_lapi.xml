<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 47: 拉坯机旁边的小桌 (12 loose) -->
<semantic_map frame="robot">
  <object id="1" name="陶杯" color="绿" shape="cylinder" x="0.305" y="0.190" z="0.6625" size="0.075"/>
  <object id="2" name="陶杯" color="白" shape="cylinder" x="0.305" y="0.065" z="0.6625" size="0.075"/>
  <object id="3" name="陶杯" color="绿" shape="cylinder" x="0.305" y="-0.060" z="0.6625" size="0.075"/>
  <object id="4" name="陶杯" color="绿" shape="cylinder" x="0.305" y="-0.185" z="0.6625" size="0.075"/>
  <object id="5" name="泥板" color="灰" shape="box" x="0.305" y="-0.310" z="0.6850" size="0.120"/>
  <object id="6" name="刮片" color="黄" shape="box" x="0.455" y="0.215" z="0.6800" size="0.110"/>
  <object id="7" name="刮片" color="黄" shape="box" x="0.455" y="0.085" z="0.6575" size="0.065"/>
  <object id="8" name="刮片" color="红" shape="box" x="0.455" y="-0.045" z="0.6575" size="0.065"/>
  <object id="9" name="陶罐" color="棕" shape="cylinder" x="0.455" y="-0.180" z="0.6900" size="0.130"/>
  <object id="10" name="陶罐" color="白" shape="cylinder" x="0.605" y="0.140" z="0.6900" size="0.130"/>
  <object id="11" name="泥板" color="白" shape="box" x="0.605" y="-0.010" z="0.6850" size="0.120"/>
  <object id="12" name="刷子" color="绿" shape="cylinder" x="0.605" y="-0.160" z="0.7000" size="0.150"/>
  <object id="13" name="桶" color="红" shape="box" x="0.790" y="0.440" z="0.6500" size="0.260"/>
  <object id="14" name="桶" color="红" shape="box" x="0.790" y="-0.430" z="0.6500" size="0.260"/>
  <object id="15" name="篮子" color="绿" shape="box" x="0.360" y="0.500" z="0.6500" size="0.250"/>
  <object id="16" name="陶杯" color="白" shape="cylinder" x="0.775" y="0.420" z="0.6625" size="0.075"/>
  <object id="17" name="刮片" color="红" shape="box" x="0.815" y="0.465" z="0.6575" size="0.065"/>
</semantic_map>
