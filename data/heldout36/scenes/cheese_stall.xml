<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 36: farmers' market cheese and bread stall. Front row goudas red 1 / yellow 2 / red 3, white brie 4; row 2 cheddars big orange 5 / small orange 6 / small white 7, white brie 8; row 3 brown sourdoughs 9 and 11 either side of a yellow focaccia 10. White tray front left (12) holding a small white cheddar 16 and a red gouda 17; green box front right (13); TWO YELLOW BASKETS at the back, left (14) and right (15). -->
<semantic_map frame="robot">
  <object id="1" name="gouda" color="red" shape="cylinder" x="0.300" y="0.220" z="0.6850" size="0.120"/>
  <object id="2" name="gouda" color="yellow" shape="cylinder" x="0.300" y="0.070" z="0.6850" size="0.120"/>
  <object id="3" name="gouda" color="red" shape="cylinder" x="0.300" y="-0.080" z="0.6850" size="0.120"/>
  <object id="4" name="brie" color="white" shape="cylinder" x="0.300" y="-0.230" z="0.6800" size="0.110"/>
  <object id="5" name="cheddar" color="orange" shape="box" x="0.450" y="0.240" z="0.6950" size="0.140"/>
  <object id="6" name="cheddar" color="orange" shape="box" x="0.450" y="0.090" z="0.6700" size="0.090"/>
  <object id="7" name="cheddar" color="white" shape="box" x="0.450" y="-0.060" z="0.6700" size="0.090"/>
  <object id="8" name="brie" color="white" shape="cylinder" x="0.450" y="-0.220" z="0.6800" size="0.110"/>
  <object id="9" name="sourdough" color="brown" shape="sphere" x="0.620" y="0.200" z="0.7250" size="0.200"/>
  <object id="10" name="focaccia" color="yellow" shape="box" x="0.620" y="0.010" z="0.7150" size="0.180"/>
  <object id="11" name="sourdough" color="brown" shape="sphere" x="0.620" y="-0.190" z="0.7250" size="0.200"/>
  <object id="12" name="tray" color="white" shape="box" x="0.320" y="0.500" z="0.6500" size="0.280"/>
  <object id="13" name="box" color="green" shape="box" x="0.330" y="-0.520" z="0.6500" size="0.260"/>
  <object id="14" name="basket" color="yellow" shape="box" x="0.800" y="0.360" z="0.6500" size="0.280"/>
  <object id="15" name="basket" color="yellow" shape="box" x="0.800" y="-0.360" z="0.6500" size="0.280"/>
  <object id="16" name="cheddar" color="white" shape="box" x="0.300" y="0.480" z="0.6700" size="0.090"/>
  <object id="17" name="gouda" color="red" shape="cylinder" x="0.350" y="0.530" z="0.6850" size="0.120"/>
</semantic_map>
