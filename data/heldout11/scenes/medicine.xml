<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 11: Medicine cabinet, crowded (16 loose): front row bottles brown big, brown small, white, brown small, orange; row 2 tubes white/red/white, silver thermometer, beige bandages big/small; row 3 pink plasters x2, blue syringe, silver tweezers, green jar. Orange box (left), yellow bin (right), silver tray (back) holding a red tube (20) and a white bottle (21). -->
<semantic_map frame="robot">
  <object id="1" name="bottle" color="brown" shape="cylinder" x="0.280" y="0.300" z="0.6850" size="0.120"/>
  <object id="2" name="bottle" color="brown" shape="cylinder" x="0.280" y="0.180" z="0.6650" size="0.080"/>
  <object id="3" name="bottle" color="white" shape="cylinder" x="0.280" y="0.060" z="0.6650" size="0.080"/>
  <object id="4" name="bottle" color="brown" shape="cylinder" x="0.280" y="-0.060" z="0.6650" size="0.080"/>
  <object id="5" name="bottle" color="orange" shape="cylinder" x="0.280" y="-0.180" z="0.6650" size="0.080"/>
  <object id="6" name="tube" color="white" shape="cylinder" x="0.420" y="0.280" z="0.6950" size="0.140"/>
  <object id="7" name="tube" color="red" shape="cylinder" x="0.420" y="0.160" z="0.6950" size="0.140"/>
  <object id="8" name="tube" color="white" shape="cylinder" x="0.420" y="0.040" z="0.6950" size="0.140"/>
  <object id="9" name="thermometer" color="silver" shape="cylinder" x="0.420" y="-0.100" z="0.6900" size="0.130"/>
  <object id="10" name="bandage" color="beige" shape="cylinder" x="0.420" y="-0.240" z="0.6750" size="0.100"/>
  <object id="11" name="bandage" color="beige" shape="cylinder" x="0.420" y="-0.360" z="0.6550" size="0.060"/>
  <object id="12" name="plaster" color="pink" shape="box" x="0.580" y="0.250" z="0.6600" size="0.070"/>
  <object id="13" name="plaster" color="pink" shape="box" x="0.580" y="0.120" z="0.6600" size="0.070"/>
  <object id="14" name="syringe" color="blue" shape="cylinder" x="0.580" y="-0.020" z="0.6850" size="0.120"/>
  <object id="15" name="tweezers" color="silver" shape="box" x="0.580" y="-0.160" z="0.6750" size="0.100"/>
  <object id="16" name="jar" color="green" shape="cylinder" x="0.580" y="-0.300" z="0.6700" size="0.090"/>
  <object id="17" name="box" color="orange" shape="box" x="0.320" y="0.600" z="0.6500" size="0.240"/>
  <object id="18" name="bin" color="yellow" shape="cylinder" x="0.340" y="-0.580" z="0.6500" size="0.240"/>
  <object id="19" name="tray" color="silver" shape="box" x="0.800" y="0.100" z="0.6500" size="0.300"/>
  <object id="20" name="tube" color="red" shape="cylinder" x="0.780" y="0.140" z="0.6950" size="0.140"/>
  <object id="21" name="bottle" color="white" shape="cylinder" x="0.820" y="0.050" z="0.6650" size="0.080"/>
</semantic_map>
