<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 19: sewing corner: front row 6 spools red/white/black/red/white/red; row 2 buttons blue big, blue small, black small, blue small + red pincushion + silver thimble; row 3 silver scissors, black zipper, white bobbin. TWO YELLOW BOXES left (16) and right (17) at the same x; green basket at the back (18) holding a white spool 19 and a small black button 20 -->
<semantic_map frame="robot">
  <object id="1" name="spool" color="red" shape="cylinder" x="0.330" y="0.240" z="0.6550" size="0.060"/>
  <object id="2" name="spool" color="white" shape="cylinder" x="0.330" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="spool" color="black" shape="cylinder" x="0.330" y="0.020" z="0.6550" size="0.060"/>
  <object id="4" name="spool" color="red" shape="cylinder" x="0.330" y="-0.090" z="0.6550" size="0.060"/>
  <object id="5" name="spool" color="white" shape="cylinder" x="0.330" y="-0.200" z="0.6550" size="0.060"/>
  <object id="6" name="spool" color="red" shape="cylinder" x="0.330" y="-0.310" z="0.6550" size="0.060"/>
  <object id="7" name="button" color="blue" shape="cylinder" x="0.480" y="0.250" z="0.6475" size="0.045"/>
  <object id="8" name="button" color="blue" shape="cylinder" x="0.480" y="0.150" z="0.6375" size="0.025"/>
  <object id="9" name="button" color="black" shape="cylinder" x="0.480" y="0.060" z="0.6375" size="0.025"/>
  <object id="10" name="button" color="blue" shape="cylinder" x="0.480" y="-0.030" z="0.6375" size="0.025"/>
  <object id="11" name="pincushion" color="red" shape="sphere" x="0.480" y="-0.160" z="0.6750" size="0.100"/>
  <object id="12" name="thimble" color="silver" shape="cylinder" x="0.480" y="-0.280" z="0.6400" size="0.030"/>
  <object id="13" name="scissors" color="silver" shape="box" x="0.630" y="0.200" z="0.7150" size="0.180"/>
  <object id="14" name="zipper" color="black" shape="box" x="0.630" y="0.020" z="0.7250" size="0.200"/>
  <object id="15" name="bobbin" color="white" shape="cylinder" x="0.630" y="-0.150" z="0.6425" size="0.035"/>
  <object id="16" name="box" color="yellow" shape="box" x="0.420" y="0.550" z="0.6500" size="0.260"/>
  <object id="17" name="box" color="yellow" shape="box" x="0.420" y="-0.560" z="0.6500" size="0.260"/>
  <object id="18" name="basket" color="green" shape="box" x="0.850" y="0.100" z="0.6500" size="0.300"/>
  <object id="19" name="spool" color="white" shape="cylinder" x="0.830" y="0.130" z="0.6550" size="0.060"/>
  <object id="20" name="button" color="black" shape="cylinder" x="0.870" y="0.060" z="0.6375" size="0.025"/>
</semantic_map>
