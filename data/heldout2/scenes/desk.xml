<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out set 2: an office desk. Robot frame (REP 103). Cups: big white (1), small white (2, 4), small red (3), small blue on the tray (15). Bottles: big green (5), small green (6), small blue (7). Cans (one size): silver (8), red (9, 10), another silver one in the bin (14). Bin on the right (11), tray on the left (12), box at the back (13). -->
<semantic_map frame="robot">
  <object id="1" name="cup" color="white" shape="cylinder" x="0.300" y="0.200" z="0.670" size="0.090"/>
  <object id="2" name="cup" color="white" shape="cylinder" x="0.450" y="0.280" z="0.657" size="0.065"/>
  <object id="3" name="cup" color="red" shape="cylinder" x="0.350" y="-0.050" z="0.657" size="0.065"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.540" y="0.120" z="0.657" size="0.065"/>
  <object id="5" name="bottle" color="green" shape="cylinder" x="0.600" y="-0.150" z="0.725" size="0.200"/>
  <object id="6" name="bottle" color="green" shape="cylinder" x="0.400" y="-0.200" z="0.695" size="0.140"/>
  <object id="7" name="bottle" color="blue" shape="cylinder" x="0.650" y="0.050" z="0.695" size="0.140"/>
  <object id="8" name="can" color="silver" shape="cylinder" x="0.250" y="-0.280" z="0.685" size="0.120"/>
  <object id="9" name="can" color="red" shape="cylinder" x="0.500" y="-0.320" z="0.685" size="0.120"/>
  <object id="10" name="can" color="red" shape="cylinder" x="0.650" y="0.250" z="0.685" size="0.120"/>
  <object id="11" name="bin" color="gray" shape="cylinder" x="0.350" y="-0.550" z="0.765" size="0.280"/>
  <object id="12" name="tray" color="black" shape="box" x="0.350" y="0.550" z="0.640" size="0.300"/>
  <object id="13" name="box" color="brown" shape="box" x="0.850" y="0.000" z="0.700" size="0.300"/>
  <object id="14" name="can" color="silver" shape="cylinder" x="0.360" y="-0.550" z="0.700" size="0.120"/>
  <object id="15" name="cup" color="blue" shape="cylinder" x="0.340" y="0.560" z="0.672" size="0.065"/>
</semantic_map>
