<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 22: fishmonger's counter (15 loose). Front row prawns pink/grey/pink/pink + 2 yellow lemon wedges; row 2 scallops big white 7 / small white 8 / small orange 9, clams brown 10 / white 11; row 3 brown cockle, red crayfish, white cuttlefish, silver herring. White box front left (16) holding a pink prawn 20 and a white clam 21; grey bucket front right (17); TWO BLUE BOWLS at the back, left (18) and right (19). -->
<semantic_map frame="robot">
  <object id="1" name="prawn" color="pink" shape="cylinder" x="0.300" y="0.270" z="0.6600" size="0.070"/>
  <object id="2" name="prawn" color="grey" shape="cylinder" x="0.300" y="0.150" z="0.6600" size="0.070"/>
  <object id="3" name="prawn" color="pink" shape="cylinder" x="0.300" y="0.030" z="0.6600" size="0.070"/>
  <object id="4" name="prawn" color="pink" shape="cylinder" x="0.300" y="-0.090" z="0.6600" size="0.070"/>
  <object id="5" name="lemon" color="yellow" shape="wedge" x="0.300" y="-0.210" z="0.6500" size="0.050"/>
  <object id="6" name="lemon" color="yellow" shape="wedge" x="0.300" y="-0.330" z="0.6500" size="0.050"/>
  <object id="7" name="scallop" color="white" shape="sphere" x="0.450" y="0.250" z="0.6750" size="0.100"/>
  <object id="8" name="scallop" color="white" shape="sphere" x="0.450" y="0.110" z="0.6575" size="0.065"/>
  <object id="9" name="scallop" color="orange" shape="sphere" x="0.450" y="-0.030" z="0.6575" size="0.065"/>
  <object id="10" name="clam" color="brown" shape="sphere" x="0.450" y="-0.170" z="0.6550" size="0.060"/>
  <object id="11" name="clam" color="white" shape="sphere" x="0.450" y="-0.300" z="0.6550" size="0.060"/>
  <object id="12" name="cockle" color="brown" shape="sphere" x="0.610" y="0.200" z="0.6500" size="0.050"/>
  <object id="13" name="crayfish" color="red" shape="box" x="0.610" y="0.060" z="0.7000" size="0.150"/>
  <object id="14" name="cuttlefish" color="white" shape="box" x="0.610" y="-0.100" z="0.7250" size="0.200"/>
  <object id="15" name="herring" color="silver" shape="box" x="0.610" y="-0.270" z="0.7450" size="0.240"/>
  <object id="16" name="box" color="white" shape="box" x="0.350" y="0.590" z="0.6500" size="0.260"/>
  <object id="17" name="bucket" color="grey" shape="cylinder" x="0.360" y="-0.600" z="0.6500" size="0.240"/>
  <object id="18" name="bowl" color="blue" shape="cylinder" x="0.800" y="0.380" z="0.6500" size="0.220"/>
  <object id="19" name="bowl" color="blue" shape="cylinder" x="0.800" y="-0.400" z="0.6500" size="0.220"/>
  <object id="20" name="prawn" color="pink" shape="cylinder" x="0.330" y="0.610" z="0.6600" size="0.070"/>
  <object id="21" name="clam" color="white" shape="sphere" x="0.380" y="0.560" z="0.6550" size="0.060"/>
</semantic_map>
