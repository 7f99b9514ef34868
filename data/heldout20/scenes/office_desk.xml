<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="stapler" color="red" shape="box" x="0.300" y="0.200" z="0.700" size="0.150"/>
  <object id="2" name="stapler" color="black" shape="box" x="0.300" y="0.070" z="0.700" size="0.150"/>
  <object id="3" name="stapler" color="red" shape="box" x="0.300" y="-0.050" z="0.700" size="0.150"/>
  <object id="4" name="stapler" color="grey" shape="box" x="0.300" y="-0.170" z="0.700" size="0.150"/>
  <object id="5" name="notepad" color="yellow" shape="box" x="0.440" y="0.200" z="0.663" size="0.076"/>
  <object id="6" name="notepad" color="pink" shape="box" x="0.440" y="0.090" z="0.663" size="0.076"/>
  <object id="7" name="notepad" color="yellow" shape="box" x="0.440" y="-0.020" z="0.663" size="0.076"/>
  <object id="8" name="mug" color="white" shape="cylinder" x="0.440" y="-0.150" z="0.685" size="0.120"/>
  <object id="9" name="mug" color="white" shape="cylinder" x="0.580" y="0.200" z="0.667" size="0.085"/>
  <object id="10" name="mug" color="blue" shape="cylinder" x="0.580" y="0.070" z="0.667" size="0.085"/>
  <object id="11" name="pen" color="blue" shape="cylinder" x="0.580" y="-0.050" z="0.695" size="0.140"/>
  <object id="12" name="pen" color="red" shape="cylinder" x="0.580" y="-0.140" z="0.695" size="0.140"/>
  <object id="13" name="tray" color="black" shape="box" x="0.400" y="0.440" z="0.650" size="0.300"/>
  <object id="14" name="tray" color="black" shape="box" x="0.400" y="-0.440" z="0.650" size="0.300"/>
  <object id="15" name="bin" color="blue" shape="cylinder" x="0.780" y="0.000" z="0.650" size="0.240"/>
  <object id="16" name="pen" color="black" shape="cylinder" x="0.420" y="0.450" z="0.695" size="0.140"/>
  <object id="17" name="notepad" color="yellow" shape="box" x="0.390" y="-0.430" z="0.663" size="0.076"/>
</semantic_map>
