<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.300" y="0.270" z="0.6700" size="0.090"/>
  <object id="2" name="apple" color="red" shape="sphere" x="0.300" y="0.090" z="0.6575" size="0.065"/>
  <object id="3" name="apple" color="green" shape="sphere" x="0.300" y="-0.090" z="0.6575" size="0.065"/>
  <object id="4" name="apple" color="red" shape="sphere" x="0.300" y="-0.270" z="0.6575" size="0.065"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.480" y="0.270" z="0.6700" size="0.090"/>
  <object id="6" name="apple" color="red" shape="sphere" x="0.480" y="0.090" z="0.6575" size="0.065"/>
  <object id="7" name="apple" color="green" shape="sphere" x="0.480" y="-0.090" z="0.6575" size="0.065"/>
  <object id="8" name="apple" color="green" shape="sphere" x="0.480" y="-0.270" z="0.6700" size="0.090"/>
  <object id="9" name="orange" color="orange" shape="sphere" x="0.620" y="0.280" z="0.6650" size="0.080"/>
  <object id="10" name="pear" color="yellow" shape="sphere" x="0.620" y="0.140" z="0.6675" size="0.085"/>
  <object id="11" name="lemon" color="yellow" shape="sphere" x="0.620" y="-0.280" z="0.6600" size="0.070"/>
  <object id="12" name="basket" color="green" shape="box" x="0.360" y="0.550" z="0.6500" size="0.280"/>
  <object id="13" name="box" color="red" shape="box" x="0.360" y="-0.550" z="0.6500" size="0.280"/>
  <object id="14" name="bowl" color="orange" shape="cylinder" x="0.680" y="-0.080" z="0.6500" size="0.180"/>
</semantic_map>
