<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 18: bathroom shelf: front row 4 toothpastes white/blue/white/red; row 2 lotions white big, white small, pink small + shampoos green, yellow; row 3 yellow loofah, white floss, purple perfume, red lipstick. White tray (left front, 14), blue bucket (right, 15), white basket (back left, 16) holding a small pink lotion 17 and a floss 18. -->
<semantic_map frame="robot">
  <object id="1" name="toothpaste" color="white" shape="cylinder" x="0.300" y="0.250" z="0.7050" size="0.160"/>
  <object id="2" name="toothpaste" color="blue" shape="cylinder" x="0.300" y="0.110" z="0.7050" size="0.160"/>
  <object id="3" name="toothpaste" color="white" shape="cylinder" x="0.300" y="-0.030" z="0.7050" size="0.160"/>
  <object id="4" name="toothpaste" color="red" shape="cylinder" x="0.300" y="-0.170" z="0.7050" size="0.160"/>
  <object id="5" name="lotion" color="white" shape="cylinder" x="0.460" y="0.260" z="0.7150" size="0.180"/>
  <object id="6" name="lotion" color="white" shape="cylinder" x="0.460" y="0.110" z="0.6800" size="0.110"/>
  <object id="7" name="lotion" color="pink" shape="cylinder" x="0.460" y="-0.030" z="0.6800" size="0.110"/>
  <object id="8" name="shampoo" color="green" shape="cylinder" x="0.460" y="-0.180" z="0.7250" size="0.200"/>
  <object id="9" name="shampoo" color="yellow" shape="cylinder" x="0.460" y="-0.320" z="0.7250" size="0.200"/>
  <object id="10" name="loofah" color="yellow" shape="sphere" x="0.620" y="0.220" z="0.6850" size="0.120"/>
  <object id="11" name="floss" color="white" shape="box" x="0.620" y="0.080" z="0.6500" size="0.050"/>
  <object id="12" name="perfume" color="purple" shape="box" x="0.620" y="-0.060" z="0.6700" size="0.090"/>
  <object id="13" name="lipstick" color="red" shape="cylinder" x="0.620" y="-0.200" z="0.6600" size="0.070"/>
  <object id="14" name="tray" color="white" shape="box" x="0.330" y="0.540" z="0.6500" size="0.240"/>
  <object id="15" name="bucket" color="blue" shape="cylinder" x="0.420" y="-0.560" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="white" shape="box" x="0.790" y="0.250" z="0.6500" size="0.260"/>
  <object id="17" name="lotion" color="pink" shape="cylinder" x="0.780" y="0.280" z="0.6800" size="0.110"/>
  <object id="18" name="floss" color="white" shape="box" x="0.800" y="0.220" z="0.6500" size="0.050"/>
</semantic_map>
