<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 14: First-aid shelf: front row of 5 vials (blue, white, blue, blue, green; one size); row 2 white gauze rolls big/small, blue mask, white mask; row 3 inhalers red/blue, sprays big green / small white. White box (left), red box (right), white tray (back) holding a blue vial (17) and a small white gauze roll (18). -->
<semantic_map frame="robot">
  <object id="1" name="vial" color="blue" shape="cylinder" x="0.300" y="0.240" z="0.6550" size="0.060"/>
  <object id="2" name="vial" color="white" shape="cylinder" x="0.300" y="0.120" z="0.6550" size="0.060"/>
  <object id="3" name="vial" color="blue" shape="cylinder" x="0.300" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="vial" color="blue" shape="cylinder" x="0.300" y="-0.120" z="0.6550" size="0.060"/>
  <object id="5" name="vial" color="green" shape="cylinder" x="0.300" y="-0.240" z="0.6550" size="0.060"/>
  <object id="6" name="gauze" color="white" shape="cylinder" x="0.450" y="0.250" z="0.6800" size="0.110"/>
  <object id="7" name="gauze" color="white" shape="cylinder" x="0.450" y="0.120" z="0.6600" size="0.070"/>
  <object id="8" name="mask" color="blue" shape="box" x="0.450" y="-0.020" z="0.7000" size="0.150"/>
  <object id="9" name="mask" color="white" shape="box" x="0.450" y="-0.180" z="0.7000" size="0.150"/>
  <object id="10" name="inhaler" color="red" shape="box" x="0.600" y="0.220" z="0.6700" size="0.090"/>
  <object id="11" name="inhaler" color="blue" shape="box" x="0.600" y="0.080" z="0.6700" size="0.090"/>
  <object id="12" name="spray" color="green" shape="cylinder" x="0.600" y="-0.060" z="0.6950" size="0.140"/>
  <object id="13" name="spray" color="white" shape="cylinder" x="0.600" y="-0.200" z="0.6700" size="0.090"/>
  <object id="14" name="box" color="white" shape="box" x="0.320" y="0.560" z="0.6500" size="0.240"/>
  <object id="15" name="box" color="red" shape="box" x="0.320" y="-0.560" z="0.6500" size="0.240"/>
  <object id="16" name="tray" color="white" shape="box" x="0.800" y="0.000" z="0.6500" size="0.300"/>
  <object id="17" name="vial" color="blue" shape="cylinder" x="0.790" y="0.040" z="0.6550" size="0.060"/>
  <object id="18" name="gauze" color="white" shape="cylinder" x="0.810" y="-0.060" z="0.6600" size="0.070"/>
</semantic_map>
