<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 28: school art-class table (15 loose). Front row 4 paint pots blue/yellow/blue/red (even, no middle pot); row 2 brushes big brown 5 / small brown 6 / small white 7, yellow roller 8; row 3 pastels pink/pink/blue/pink/purple (middle pink = 10, middle of the row = 11); row 4 stencils green 14 / orange 15. Blue bucket front left (18) holding a small brown brush 20; yellow box back left (19) holding a pink pastel 21; TWO WHITE TRAYS on the right, front (16) and back (17). -->
<semantic_map frame="robot">
  <object id="1" name="pot" color="blue" shape="cylinder" x="0.305" y="0.200" z="0.6650" size="0.080"/>
  <object id="2" name="pot" color="yellow" shape="cylinder" x="0.305" y="0.070" z="0.6650" size="0.080"/>
  <object id="3" name="pot" color="blue" shape="cylinder" x="0.305" y="-0.060" z="0.6650" size="0.080"/>
  <object id="4" name="pot" color="red" shape="cylinder" x="0.305" y="-0.190" z="0.6650" size="0.080"/>
  <object id="5" name="brush" color="brown" shape="cylinder" x="0.440" y="0.230" z="0.7250" size="0.200"/>
  <object id="6" name="brush" color="brown" shape="cylinder" x="0.440" y="0.080" z="0.6900" size="0.130"/>
  <object id="7" name="brush" color="white" shape="cylinder" x="0.440" y="-0.070" z="0.6900" size="0.130"/>
  <object id="8" name="roller" color="yellow" shape="cylinder" x="0.440" y="-0.220" z="0.7000" size="0.150"/>
  <object id="9" name="pastel" color="pink" shape="cylinder" x="0.575" y="0.240" z="0.6550" size="0.060"/>
  <object id="10" name="pastel" color="pink" shape="cylinder" x="0.575" y="0.120" z="0.6550" size="0.060"/>
  <object id="11" name="pastel" color="blue" shape="cylinder" x="0.575" y="0.000" z="0.6550" size="0.060"/>
  <object id="12" name="pastel" color="pink" shape="cylinder" x="0.575" y="-0.120" z="0.6550" size="0.060"/>
  <object id="13" name="pastel" color="purple" shape="cylinder" x="0.575" y="-0.240" z="0.6550" size="0.060"/>
  <object id="14" name="stencil" color="green" shape="box" x="0.700" y="0.060" z="0.6850" size="0.120"/>
  <object id="15" name="stencil" color="orange" shape="box" x="0.700" y="-0.090" z="0.6850" size="0.120"/>
  <object id="16" name="tray" color="white" shape="box" x="0.335" y="-0.545" z="0.6500" size="0.280"/>
  <object id="17" name="tray" color="white" shape="box" x="0.765" y="-0.420" z="0.6500" size="0.280"/>
  <object id="18" name="bucket" color="blue" shape="cylinder" x="0.345" y="0.545" z="0.6500" size="0.220"/>
  <object id="19" name="box" color="yellow" shape="box" x="0.770" y="0.420" z="0.6500" size="0.240"/>
  <object id="20" name="brush" color="brown" shape="cylinder" x="0.350" y="0.520" z="0.6900" size="0.130"/>
  <object id="21" name="pastel" color="pink" shape="cylinder" x="0.750" y="0.400" z="0.6550" size="0.060"/>
</semantic_map>
