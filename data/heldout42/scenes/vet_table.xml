<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 42: veterinary clinic table. Front row 4 tablets pink/white/pink/pink (even); row 2 catheters big yellow 5 / small yellow 6 / small purple 7, black otoscope 8; row 3 biscuits brown 9, 10 / orange 11, grey scanner 12; back green suture 13. TWO GREY BOWLS at the front, left (14, holding a brown biscuit 18) and right (15, empty); white tray back right (16) holding a white tablet 19 and a small purple catheter 20; yellow bin back left (17, empty). -->
<semantic_map frame="robot">
  <object id="1" name="tablet" color="pink" shape="cylinder" x="0.300" y="0.250" z="0.6400" size="0.030"/>
  <object id="2" name="tablet" color="white" shape="cylinder" x="0.300" y="0.110" z="0.6400" size="0.030"/>
  <object id="3" name="tablet" color="pink" shape="cylinder" x="0.300" y="-0.040" z="0.6400" size="0.030"/>
  <object id="4" name="tablet" color="pink" shape="cylinder" x="0.300" y="-0.190" z="0.6400" size="0.030"/>
  <object id="5" name="catheter" color="yellow" shape="cylinder" x="0.450" y="0.260" z="0.7150" size="0.180"/>
  <object id="6" name="catheter" color="yellow" shape="cylinder" x="0.450" y="0.090" z="0.6800" size="0.110"/>
  <object id="7" name="catheter" color="purple" shape="cylinder" x="0.450" y="-0.070" z="0.6800" size="0.110"/>
  <object id="8" name="otoscope" color="black" shape="cylinder" x="0.450" y="-0.230" z="0.7050" size="0.160"/>
  <object id="9" name="biscuit" color="brown" shape="box" x="0.600" y="0.200" z="0.6550" size="0.060"/>
  <object id="10" name="biscuit" color="brown" shape="box" x="0.600" y="0.060" z="0.6550" size="0.060"/>
  <object id="11" name="biscuit" color="orange" shape="box" x="0.600" y="-0.080" z="0.6550" size="0.060"/>
  <object id="12" name="scanner" color="grey" shape="box" x="0.600" y="-0.240" z="0.7100" size="0.170"/>
  <object id="13" name="suture" color="green" shape="box" x="0.740" y="0.050" z="0.6550" size="0.060"/>
  <object id="14" name="bowl" color="grey" shape="cylinder" x="0.345" y="0.568" z="0.6500" size="0.200"/>
  <object id="15" name="bowl" color="grey" shape="cylinder" x="0.345" y="-0.568" z="0.6500" size="0.200"/>
  <object id="16" name="tray" color="white" shape="box" x="0.760" y="-0.470" z="0.6500" size="0.300"/>
  <object id="17" name="bin" color="yellow" shape="cylinder" x="0.788" y="0.456" z="0.6500" size="0.240"/>
  <object id="18" name="biscuit" color="brown" shape="box" x="0.350" y="0.540" z="0.6550" size="0.060"/>
  <object id="19" name="tablet" color="white" shape="cylinder" x="0.740" y="-0.450" z="0.6400" size="0.030"/>
  <object id="20" name="catheter" color="purple" shape="cylinder" x="0.790" y="-0.500" z="0.6800" size="0.110"/>
</semantic_map>
