<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 11: Garden potting bench: front row bulbs brown big, brown small, purple small, brown small; row 2 trowels green, orange, radishes red, white; row 3 pinecone, white label, green seedling. Two BLACK trays on the left, front (12, a small brown bulb 13 inside) and back (14); orange bucket on the right (15). -->
<semantic_map frame="robot">
  <object id="1" name="bulb" color="brown" shape="sphere" x="0.300" y="0.220" z="0.6600" size="0.070"/>
  <object id="2" name="bulb" color="brown" shape="sphere" x="0.300" y="0.100" z="0.6475" size="0.045"/>
  <object id="3" name="bulb" color="purple" shape="sphere" x="0.300" y="-0.020" z="0.6475" size="0.045"/>
  <object id="4" name="bulb" color="brown" shape="sphere" x="0.300" y="-0.140" z="0.6475" size="0.045"/>
  <object id="5" name="trowel" color="green" shape="box" x="0.460" y="0.240" z="0.7500" size="0.250"/>
  <object id="6" name="trowel" color="orange" shape="box" x="0.460" y="0.040" z="0.7500" size="0.250"/>
  <object id="7" name="radish" color="red" shape="sphere" x="0.460" y="-0.120" z="0.6500" size="0.050"/>
  <object id="8" name="radish" color="white" shape="sphere" x="0.460" y="-0.240" z="0.6500" size="0.050"/>
  <object id="9" name="pinecone" color="brown" shape="sphere" x="0.620" y="0.180" z="0.6700" size="0.090"/>
  <object id="10" name="label" color="white" shape="box" x="0.620" y="0.020" z="0.6650" size="0.080"/>
  <object id="11" name="seedling" color="green" shape="cylinder" x="0.620" y="-0.140" z="0.6850" size="0.120"/>
  <object id="12" name="tray" color="black" shape="box" x="0.350" y="0.580" z="0.6500" size="0.300"/>
  <object id="13" name="bulb" color="brown" shape="sphere" x="0.360" y="0.560" z="0.6475" size="0.045"/>
  <object id="14" name="tray" color="black" shape="box" x="0.760" y="0.520" z="0.6500" size="0.300"/>
  <object id="15" name="bucket" color="orange" shape="cylinder" x="0.400" y="-0.560" z="0.6500" size="0.260"/>
</semantic_map>
