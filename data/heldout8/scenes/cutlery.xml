<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="spoon" color="silver" shape="cylinder" x="0.300" y="0.320" z="0.7150" size="0.180"/>
  <object id="2" name="spoon" color="silver" shape="cylinder" x="0.440" y="0.320" z="0.6850" size="0.120"/>
  <object id="3" name="spoon" color="brown" shape="cylinder" x="0.580" y="0.320" z="0.7150" size="0.180"/>
  <object id="4" name="fork" color="silver" shape="cylinder" x="0.280" y="0.120" z="0.7000" size="0.150"/>
  <object id="5" name="fork" color="silver" shape="cylinder" x="0.280" y="0.000" z="0.7000" size="0.150"/>
  <object id="6" name="fork" color="silver" shape="cylinder" x="0.280" y="-0.120" z="0.7000" size="0.150"/>
  <object id="7" name="plate" color="white" shape="cylinder" x="0.360" y="-0.340" z="0.7350" size="0.220"/>
  <object id="8" name="plate" color="blue" shape="cylinder" x="0.620" y="-0.320" z="0.7050" size="0.160"/>
  <object id="9" name="lid" color="red" shape="cylinder" x="0.800" y="-0.120" z="0.6750" size="0.100"/>
  <object id="10" name="lid" color="green" shape="cylinder" x="0.800" y="0.140" z="0.6750" size="0.100"/>
  <object id="11" name="knife" color="silver" shape="cylinder" x="0.740" y="0.330" z="0.7250" size="0.200"/>
  <object id="12" name="fork" color="silver" shape="cylinder" x="0.560" y="0.020" z="0.7000" size="0.150"/>
  <object id="13" name="tray" color="grey" shape="box" x="0.550" y="0.000" z="0.6500" size="0.260"/>
  <object id="14" name="bucket" color="white" shape="cylinder" x="0.380" y="0.620" z="0.6500" size="0.260"/>
  <object id="15" name="box" color="brown" shape="box" x="0.380" y="-0.640" z="0.6500" size="0.280"/>
</semantic_map>
