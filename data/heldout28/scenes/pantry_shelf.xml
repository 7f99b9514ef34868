<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 28: pantry shelf (13 loose). Front row 5 spice pouches red/green/red/orange/red; row 2 canisters big white 6 / small white 7 / small green 8, yellow honey 9; row 3 brown vinegars 10, 11, white sack 12, yellow noodles 13. Brown box (crate) front left (14) holding a red pouch 18 and a small white canister 19; green basket front right (15); TWO BROWN BASKETS at the back, left (16) and right (17). -->
<semantic_map frame="robot">
  <object id="1" name="pouch" color="red" shape="box" x="0.300" y="0.240" z="0.6550" size="0.060"/>
  <object id="2" name="pouch" color="green" shape="box" x="0.300" y="0.120" z="0.6550" size="0.060"/>
  <object id="3" name="pouch" color="red" shape="box" x="0.300" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="pouch" color="orange" shape="box" x="0.300" y="-0.120" z="0.6550" size="0.060"/>
  <object id="5" name="pouch" color="red" shape="box" x="0.300" y="-0.240" z="0.6550" size="0.060"/>
  <object id="6" name="canister" color="white" shape="cylinder" x="0.435" y="0.230" z="0.7000" size="0.150"/>
  <object id="7" name="canister" color="white" shape="cylinder" x="0.435" y="0.090" z="0.6700" size="0.090"/>
  <object id="8" name="canister" color="green" shape="cylinder" x="0.435" y="-0.050" z="0.6700" size="0.090"/>
  <object id="9" name="honey" color="yellow" shape="cylinder" x="0.435" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="vinegar" color="brown" shape="cylinder" x="0.570" y="0.190" z="0.6950" size="0.140"/>
  <object id="11" name="vinegar" color="brown" shape="cylinder" x="0.570" y="0.040" z="0.6950" size="0.140"/>
  <object id="12" name="sack" color="white" shape="box" x="0.570" y="-0.110" z="0.7050" size="0.160"/>
  <object id="13" name="noodles" color="yellow" shape="box" x="0.570" y="-0.260" z="0.6850" size="0.120"/>
  <object id="14" name="box" color="brown" shape="box" x="0.352" y="0.533" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="green" shape="box" x="0.340" y="-0.540" z="0.6500" size="0.260"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.780" y="0.360" z="0.6500" size="0.260"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.780" y="-0.360" z="0.6500" size="0.260"/>
  <object id="18" name="pouch" color="red" shape="box" x="0.332" y="0.503" z="0.6550" size="0.060"/>
  <object id="19" name="canister" color="white" shape="cylinder" x="0.382" y="0.563" z="0.6700" size="0.090"/>
</semantic_map>
