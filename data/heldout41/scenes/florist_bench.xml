<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 41: florist's work bench, crowded (15 loose). Front row 5 carnations red/pink/red/white/red (one size); row 2 peonies big pink 6 / small pink 7 / small white 8, white lily 9, yellow sunflower 10; row 3 orchids purple 11, 12, daisies yellow 13 / white 14, green foam 15. THREE GREEN BUCKETS in a line at the back, left (16, holding a white lily 21), middle (17) and right (18); white box front left (19, empty); brown basket front right (20) holding a red carnation 22 and a yellow daisy 23. -->
<semantic_map frame="robot">
  <object id="1" name="carnation" color="red" shape="cylinder" x="0.300" y="0.250" z="0.6950" size="0.140"/>
  <object id="2" name="carnation" color="pink" shape="cylinder" x="0.300" y="0.125" z="0.6950" size="0.140"/>
  <object id="3" name="carnation" color="red" shape="cylinder" x="0.300" y="0.000" z="0.6950" size="0.140"/>
  <object id="4" name="carnation" color="white" shape="cylinder" x="0.300" y="-0.125" z="0.6950" size="0.140"/>
  <object id="5" name="carnation" color="red" shape="cylinder" x="0.300" y="-0.250" z="0.6950" size="0.140"/>
  <object id="6" name="peony" color="pink" shape="sphere" x="0.450" y="0.250" z="0.7000" size="0.150"/>
  <object id="7" name="peony" color="pink" shape="sphere" x="0.450" y="0.110" z="0.6725" size="0.095"/>
  <object id="8" name="peony" color="white" shape="sphere" x="0.450" y="-0.030" z="0.6725" size="0.095"/>
  <object id="9" name="lily" color="white" shape="cylinder" x="0.450" y="-0.170" z="0.7100" size="0.170"/>
  <object id="10" name="sunflower" color="yellow" shape="cylinder" x="0.450" y="-0.320" z="0.7250" size="0.200"/>
  <object id="11" name="orchid" color="purple" shape="cylinder" x="0.600" y="0.230" z="0.6850" size="0.120"/>
  <object id="12" name="orchid" color="purple" shape="cylinder" x="0.600" y="0.090" z="0.6850" size="0.120"/>
  <object id="13" name="daisy" color="yellow" shape="cylinder" x="0.600" y="-0.050" z="0.6600" size="0.070"/>
  <object id="14" name="daisy" color="white" shape="cylinder" x="0.600" y="-0.180" z="0.6600" size="0.070"/>
  <object id="15" name="foam" color="green" shape="box" x="0.600" y="-0.320" z="0.6800" size="0.110"/>
  <object id="16" name="bucket" color="green" shape="cylinder" x="0.790" y="0.350" z="0.6500" size="0.260"/>
  <object id="17" name="bucket" color="green" shape="cylinder" x="0.790" y="0.000" z="0.6500" size="0.260"/>
  <object id="18" name="bucket" color="green" shape="cylinder" x="0.790" y="-0.350" z="0.6500" size="0.260"/>
  <object id="19" name="box" color="white" shape="box" x="0.330" y="0.540" z="0.6500" size="0.260"/>
  <object id="20" name="basket" color="brown" shape="box" x="0.365" y="-0.560" z="0.6500" size="0.300"/>
  <object id="21" name="lily" color="white" shape="cylinder" x="0.770" y="0.330" z="0.7100" size="0.170"/>
  <object id="22" name="carnation" color="red" shape="cylinder" x="0.320" y="-0.540" z="0.6950" size="0.140"/>
  <object id="23" name="daisy" color="yellow" shape="cylinder" x="0.370" y="-0.590" z="0.6600" size="0.070"/>
</semantic_map>
