<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 29: farmers' market stall (en). Front row 5 radishes red/red/white/red/red (one size); row 2 beets big red 6 / small red 7 / big yellow 8 / small yellow 9, purple kohlrabi 10; row 3 plums purple 11, purple 12, red 13, yellow 14, green kohlrabi 15; row 4 white fennel 16. TWO BROWN CRATES on the right, front (17) and back (18); green basket front left (19, holding a red radish 21 and a purple plum 22); grey bucket back left (20, empty). -->
<semantic_map frame="robot">
  <object id="1" name="radish" color="red" shape="sphere" x="0.300" y="0.270" z="0.6475" size="0.045"/>
  <object id="2" name="radish" color="red" shape="sphere" x="0.300" y="0.140" z="0.6475" size="0.045"/>
  <object id="3" name="radish" color="white" shape="sphere" x="0.300" y="0.020" z="0.6475" size="0.045"/>
  <object id="4" name="radish" color="red" shape="sphere" x="0.300" y="-0.100" z="0.6475" size="0.045"/>
  <object id="5" name="radish" color="red" shape="sphere" x="0.300" y="-0.230" z="0.6475" size="0.045"/>
  <object id="6" name="beet" color="red" shape="sphere" x="0.450" y="0.250" z="0.6750" size="0.100"/>
  <object id="7" name="beet" color="red" shape="sphere" x="0.450" y="0.110" z="0.6575" size="0.065"/>
  <object id="8" name="beet" color="yellow" shape="sphere" x="0.450" y="-0.030" z="0.6750" size="0.100"/>
  <object id="9" name="beet" color="yellow" shape="sphere" x="0.450" y="-0.170" z="0.6575" size="0.065"/>
  <object id="10" name="kohlrabi" color="purple" shape="sphere" x="0.450" y="-0.320" z="0.6800" size="0.110"/>
  <object id="11" name="plum" color="purple" shape="sphere" x="0.600" y="0.210" z="0.6500" size="0.050"/>
  <object id="12" name="plum" color="purple" shape="sphere" x="0.600" y="0.070" z="0.6500" size="0.050"/>
  <object id="13" name="plum" color="red" shape="sphere" x="0.600" y="-0.050" z="0.6500" size="0.050"/>
  <object id="14" name="plum" color="yellow" shape="sphere" x="0.600" y="-0.180" z="0.6500" size="0.050"/>
  <object id="15" name="kohlrabi" color="green" shape="sphere" x="0.600" y="-0.330" z="0.6800" size="0.110"/>
  <object id="16" name="fennel" color="white" shape="sphere" x="0.740" y="0.020" z="0.6950" size="0.140"/>
  <object id="17" name="crate" color="brown" shape="box" x="0.360" y="-0.540" z="0.6500" size="0.280"/>
  <object id="18" name="crate" color="brown" shape="box" x="0.760" y="-0.520" z="0.6500" size="0.280"/>
  <object id="19" name="basket" color="green" shape="box" x="0.370" y="0.540" z="0.6500" size="0.240"/>
  <object id="20" name="bucket" color="grey" shape="cylinder" x="0.780" y="0.450" z="0.6500" size="0.220"/>
  <object id="21" name="radish" color="red" shape="sphere" x="0.350" y="0.520" z="0.6475" size="0.045"/>
  <object id="22" name="plum" color="purple" shape="sphere" x="0.400" y="0.560" z="0.6500" size="0.050"/>
</semantic_map>
