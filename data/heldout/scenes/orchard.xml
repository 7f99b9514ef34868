<?xml version="1.0" encoding="utf-8"?>
<!-- Held-out scene "orchard": Peaches, plums, a kiwi; bowl (left), bucket (right), tray (back). Mango in the bowl, strawberry on the tray. Robot frame (REP 103): x forward, y left, z up. -->
<semantic_map frame="robot">
  <object id="1" name="peach" color="pink" shape="sphere" x="0.400" y="0.120" z="0.667" size="0.085"/>
  <object id="2" name="peach" color="pink" shape="sphere" x="0.480" y="0.020" z="0.655" size="0.060"/>
  <object id="3" name="peach" color="pink" shape="sphere" x="0.340" y="-0.050" z="0.655" size="0.060"/>
  <object id="4" name="plum" color="purple" shape="sphere" x="0.550" y="0.150" z="0.647" size="0.045"/>
  <object id="5" name="plum" color="purple" shape="sphere" x="0.450" y="-0.140" z="0.647" size="0.045"/>
  <object id="6" name="plum" color="red" shape="sphere" x="0.300" y="0.200" z="0.647" size="0.045"/>
  <object id="7" name="kiwi" color="brown" shape="sphere" x="0.580" y="-0.060" z="0.655" size="0.060"/>
  <object id="8" name="bowl" color="white" shape="cylinder" x="0.400" y="0.380" z="0.650" size="0.200"/>
  <object id="9" name="bucket" color="blue" shape="cylinder" x="0.440" y="-0.380" z="0.650" size="0.250"/>
  <object id="10" name="tray" color="grey" shape="box" x="0.760" y="0.000" z="0.650" size="0.260"/>
  <object id="11" name="mango" color="yellow" shape="sphere" x="0.410" y="0.365" z="0.675" size="0.100"/>
  <object id="12" name="strawberry" color="red" shape="sphere" x="0.770" y="0.030" z="0.642" size="0.035"/>
</semantic_map>
