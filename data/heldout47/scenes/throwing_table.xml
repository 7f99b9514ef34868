<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 47: a potter's wheel side table (13 loose) -->
<semantic_map frame="robot">
  <object id="1" name="cup" color="white" shape="cylinder" x="0.310" y="0.205" z="0.6600" size="0.070"/>
  <object id="2" name="cup" color="brown" shape="cylinder" x="0.310" y="0.075" z="0.6600" size="0.070"/>
  <object id="3" name="cup" color="white" shape="cylinder" x="0.310" y="-0.045" z="0.6600" size="0.070"/>
  <object id="4" name="cup" color="white" shape="cylinder" x="0.310" y="-0.165" z="0.6600" size="0.070"/>
  <object id="5" name="sponge" color="yellow" shape="box" x="0.450" y="0.225" z="0.6750" size="0.100"/>
  <object id="6" name="sponge" color="yellow" shape="box" x="0.450" y="0.095" z="0.6550" size="0.060"/>
  <object id="7" name="sponge" color="blue" shape="box" x="0.450" y="-0.030" z="0.6550" size="0.060"/>
  <object id="8" name="trimmer" color="black" shape="box" x="0.450" y="-0.160" z="0.6850" size="0.120"/>
  <object id="9" name="wire" color="silver" shape="box" x="0.590" y="0.215" z="0.6800" size="0.110"/>
  <object id="10" name="brush" color="green" shape="cylinder" x="0.590" y="0.070" z="0.6950" size="0.140"/>
  <object id="11" name="brush" color="white" shape="cylinder" x="0.590" y="-0.075" z="0.6950" size="0.140"/>
  <object id="12" name="pitcher" color="red" shape="cylinder" x="0.590" y="-0.215" z="0.6850" size="0.120"/>
  <object id="13" name="rib" color="yellow" shape="box" x="0.310" y="-0.285" z="0.6700" size="0.090"/>
  <object id="14" name="bucket" color="blue" shape="box" x="0.455" y="0.470" z="0.6500" size="0.240"/>
  <object id="15" name="bucket" color="blue" shape="box" x="0.455" y="-0.480" z="0.6500" size="0.240"/>
  <object id="16" name="bowl" color="white" shape="box" x="0.805" y="0.010" z="0.6500" size="0.220"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.795" y="0.410" z="0.6500" size="0.260"/>
  <object id="18" name="cup" color="white" shape="cylinder" x="0.790" y="0.030" z="0.6600" size="0.070"/>
  <object id="19" name="sponge" color="blue" shape="box" x="0.825" y="-0.020" z="0.6550" size="0.060"/>
</semantic_map>
