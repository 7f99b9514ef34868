<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 43: wheel bench. Front row 4 freewheels silver/black/silver/silver (even, no middle freewheel; middle silver = 3); row 2 chainrings big black 5 / small black 6 / small silver 7, white sealant 8; row 3 locks yellow 9 / black 10, black kickstand 11; back: blue helmet 12. TWO BLUE TRAYS on the right, front (13) and back (14); white bucket front left (15) holding a silver freewheel 17 and a white sealant 18; green basket back left (16). -->
<semantic_map frame="robot">
  <object id="1" name="freewheel" color="silver" shape="cylinder" x="0.310" y="0.210" z="0.6700" size="0.090"/>
  <object id="2" name="freewheel" color="black" shape="cylinder" x="0.310" y="0.070" z="0.6700" size="0.090"/>
  <object id="3" name="freewheel" color="silver" shape="cylinder" x="0.310" y="-0.070" z="0.6700" size="0.090"/>
  <object id="4" name="freewheel" color="silver" shape="cylinder" x="0.310" y="-0.210" z="0.6700" size="0.090"/>
  <object id="5" name="chainring" color="black" shape="cylinder" x="0.460" y="0.230" z="0.7050" size="0.160"/>
  <object id="6" name="chainring" color="black" shape="cylinder" x="0.460" y="0.060" z="0.6800" size="0.110"/>
  <object id="7" name="chainring" color="silver" shape="cylinder" x="0.460" y="-0.090" z="0.6800" size="0.110"/>
  <object id="8" name="sealant" color="white" shape="cylinder" x="0.460" y="-0.240" z="0.6850" size="0.120"/>
  <object id="9" name="lock" color="yellow" shape="box" x="0.620" y="0.220" z="0.7000" size="0.150"/>
  <object id="10" name="lock" color="black" shape="box" x="0.620" y="0.040" z="0.7000" size="0.150"/>
  <object id="11" name="kickstand" color="black" shape="box" x="0.620" y="-0.150" z="0.7250" size="0.200"/>
  <object id="12" name="helmet" color="blue" shape="sphere" x="0.800" y="-0.020" z="0.7350" size="0.220"/>
  <object id="13" name="tray" color="blue" shape="box" x="0.360" y="-0.560" z="0.6500" size="0.280"/>
  <object id="14" name="tray" color="blue" shape="box" x="0.770" y="-0.530" z="0.6500" size="0.280"/>
  <object id="15" name="bucket" color="white" shape="cylinder" x="0.350" y="0.550" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="green" shape="box" x="0.790" y="0.430" z="0.6500" size="0.280"/>
  <object id="17" name="freewheel" color="silver" shape="cylinder" x="0.330" y="0.520" z="0.6700" size="0.090"/>
  <object id="18" name="sealant" color="white" shape="cylinder" x="0.380" y="0.590" z="0.6850" size="0.120"/>
</semantic_map>
