<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 22: bathroom cabinet (14 loose). Front row 5 toothbrushes green/white/blue/green/green; row 2 soaps big pink 6 / small pink 7 / small white 8, razors blue 9 / black 10; row 3 cotton pads white 11 / white 12 / pink 13, silver mirror 14. TWO GREEN BASKETS on the left at the same y, front (15) and back (16); white bin front right (17) holding a white pad 19 and a small pink soap 20; pink tray back right (18). -->
<semantic_map frame="robot">
  <object id="1" name="toothbrush" color="green" shape="cylinder" x="0.310" y="0.265" z="0.7150" size="0.180"/>
  <object id="2" name="toothbrush" color="white" shape="cylinder" x="0.310" y="0.135" z="0.7150" size="0.180"/>
  <object id="3" name="toothbrush" color="blue" shape="cylinder" x="0.310" y="0.005" z="0.7150" size="0.180"/>
  <object id="4" name="toothbrush" color="green" shape="cylinder" x="0.310" y="-0.125" z="0.7150" size="0.180"/>
  <object id="5" name="toothbrush" color="green" shape="cylinder" x="0.310" y="-0.255" z="0.7150" size="0.180"/>
  <object id="6" name="soap" color="pink" shape="box" x="0.465" y="0.245" z="0.6750" size="0.100"/>
  <object id="7" name="soap" color="pink" shape="box" x="0.465" y="0.110" z="0.6575" size="0.065"/>
  <object id="8" name="soap" color="white" shape="box" x="0.465" y="-0.025" z="0.6575" size="0.065"/>
  <object id="9" name="razor" color="blue" shape="box" x="0.465" y="-0.165" z="0.7000" size="0.150"/>
  <object id="10" name="razor" color="black" shape="box" x="0.465" y="-0.300" z="0.7000" size="0.150"/>
  <object id="11" name="pad" color="white" shape="cylinder" x="0.625" y="0.215" z="0.6550" size="0.060"/>
  <object id="12" name="pad" color="white" shape="cylinder" x="0.625" y="0.095" z="0.6550" size="0.060"/>
  <object id="13" name="pad" color="pink" shape="cylinder" x="0.625" y="-0.025" z="0.6550" size="0.060"/>
  <object id="14" name="mirror" color="silver" shape="cylinder" x="0.625" y="-0.190" z="0.7050" size="0.160"/>
  <object id="15" name="basket" color="green" shape="box" x="0.340" y="0.570" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="green" shape="box" x="0.775" y="0.570" z="0.6500" size="0.260"/>
  <object id="17" name="bin" color="white" shape="cylinder" x="0.350" y="-0.590" z="0.6500" size="0.260"/>
  <object id="18" name="tray" color="pink" shape="box" x="0.790" y="-0.410" z="0.6500" size="0.280"/>
  <object id="19" name="pad" color="white" shape="cylinder" x="0.330" y="-0.565" z="0.6550" size="0.060"/>
  <object id="20" name="soap" color="pink" shape="box" x="0.380" y="-0.620" z="0.6575" size="0.065"/>
</semantic_map>
