<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 27: biology lab bench. Front row 4 cuvettes purple/white/purple/purple (even); row 2 pipettes big orange 5 / small orange 6 / small white 7, blue scraper; row 3 white slides 9, 10, blue slide 11, green spreader. TWO WHITE BOXES on the right, front (13) and back (14); orange bucket front left (15); grey tray back left (16) holding a white slide 17 and a purple cuvette 18. -->
<semantic_map frame="robot">
  <object id="1" name="cuvette" color="purple" shape="box" x="0.290" y="0.270" z="0.6475" size="0.045"/>
  <object id="2" name="cuvette" color="white" shape="box" x="0.290" y="0.120" z="0.6475" size="0.045"/>
  <object id="3" name="cuvette" color="purple" shape="box" x="0.290" y="-0.030" z="0.6475" size="0.045"/>
  <object id="4" name="cuvette" color="purple" shape="box" x="0.290" y="-0.180" z="0.6475" size="0.045"/>
  <object id="5" name="pipette" color="orange" shape="cylinder" x="0.440" y="0.280" z="0.7250" size="0.200"/>
  <object id="6" name="pipette" color="orange" shape="cylinder" x="0.440" y="0.130" z="0.6850" size="0.120"/>
  <object id="7" name="pipette" color="white" shape="cylinder" x="0.440" y="-0.020" z="0.6850" size="0.120"/>
  <object id="8" name="scraper" color="blue" shape="box" x="0.440" y="-0.180" z="0.6900" size="0.130"/>
  <object id="9" name="slide" color="white" shape="box" x="0.600" y="0.230" z="0.6625" size="0.075"/>
  <object id="10" name="slide" color="white" shape="box" x="0.600" y="0.090" z="0.6625" size="0.075"/>
  <object id="11" name="slide" color="blue" shape="box" x="0.600" y="-0.050" z="0.6625" size="0.075"/>
  <object id="12" name="spreader" color="green" shape="box" x="0.600" y="-0.200" z="0.6800" size="0.110"/>
  <object id="13" name="box" color="white" shape="box" x="0.350" y="-0.500" z="0.6500" size="0.260"/>
  <object id="14" name="box" color="white" shape="box" x="0.770" y="-0.480" z="0.6500" size="0.260"/>
  <object id="15" name="bucket" color="orange" shape="cylinder" x="0.340" y="0.520" z="0.6500" size="0.240"/>
  <object id="16" name="tray" color="grey" shape="box" x="0.780" y="0.440" z="0.6500" size="0.300"/>
  <object id="17" name="slide" color="white" shape="box" x="0.760" y="0.400" z="0.6625" size="0.075"/>
  <object id="18" name="cuvette" color="purple" shape="box" x="0.820" y="0.480" z="0.6475" size="0.045"/>
</semantic_map>
