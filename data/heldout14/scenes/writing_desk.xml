<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 14: Writing desk, crowded (16 loose): front row of 5 highlighters (yellow, green, yellow, pink, yellow; one size); row 2 sharpeners big blue / small blue / small red, envelopes big/small white; row 3 stamps red/black, silver ruler, paper clips silver/black, yellow notepad. Blue tray (left), black bin (right), blue box (back) holding a pink highlighter (20) and a silver clip (21). -->
<semantic_map frame="robot">
  <object id="1" name="highlighter" color="yellow" shape="cylinder" x="0.280" y="0.260" z="0.6850" size="0.120"/>
  <object id="2" name="highlighter" color="green" shape="cylinder" x="0.280" y="0.140" z="0.6850" size="0.120"/>
  <object id="3" name="highlighter" color="yellow" shape="cylinder" x="0.280" y="0.020" z="0.6850" size="0.120"/>
  <object id="4" name="highlighter" color="pink" shape="cylinder" x="0.280" y="-0.100" z="0.6850" size="0.120"/>
  <object id="5" name="highlighter" color="yellow" shape="cylinder" x="0.280" y="-0.220" z="0.6850" size="0.120"/>
  <object id="6" name="sharpener" color="blue" shape="box" x="0.430" y="0.290" z="0.6600" size="0.070"/>
  <object id="7" name="sharpener" color="blue" shape="box" x="0.430" y="0.180" z="0.6475" size="0.045"/>
  <object id="8" name="sharpener" color="red" shape="box" x="0.430" y="0.070" z="0.6475" size="0.045"/>
  <object id="9" name="envelope" color="white" shape="box" x="0.430" y="-0.070" z="0.7150" size="0.180"/>
  <object id="10" name="envelope" color="white" shape="box" x="0.430" y="-0.230" z="0.6850" size="0.120"/>
  <object id="11" name="stamp" color="red" shape="cylinder" x="0.590" y="0.260" z="0.6450" size="0.040"/>
  <object id="12" name="stamp" color="black" shape="cylinder" x="0.590" y="0.150" z="0.6450" size="0.040"/>
  <object id="13" name="ruler" color="silver" shape="box" x="0.590" y="0.020" z="0.7250" size="0.200"/>
  <object id="14" name="clip" color="silver" shape="box" x="0.590" y="-0.100" z="0.6400" size="0.030"/>
  <object id="15" name="clip" color="black" shape="box" x="0.590" y="-0.180" z="0.6400" size="0.030"/>
  <object id="16" name="notepad" color="yellow" shape="box" x="0.590" y="-0.290" z="0.6750" size="0.100"/>
  <object id="17" name="tray" color="blue" shape="box" x="0.330" y="0.580" z="0.6500" size="0.260"/>
  <object id="18" name="bin" color="black" shape="cylinder" x="0.330" y="-0.580" z="0.6500" size="0.240"/>
  <object id="19" name="box" color="blue" shape="box" x="0.820" y="0.100" z="0.6500" size="0.240"/>
  <object id="20" name="highlighter" color="pink" shape="cylinder" x="0.810" y="0.130" z="0.6850" size="0.120"/>
  <object id="21" name="clip" color="silver" shape="box" x="0.830" y="0.060" z="0.6400" size="0.030"/>
</semantic_map>
