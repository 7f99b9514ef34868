<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 40: bicycle-repair stand. Front row 5 tyre levers blue/blue/yellow/blue/yellow; row 2 cogs big black 6 / small black 7 / small silver 8, silver crank 9; row 3 silver spokes 10, 11, green oil 12, red taillight 13. Blue tray front left (14) holding a small silver cog 18 and a yellow lever 19; TWO BLACK BOXES at the back, left (15) and right (16), both empty; grey bucket front right (17, empty). -->
<semantic_map frame="robot">
  <object id="1" name="lever" color="blue" shape="box" x="0.300" y="0.240" z="0.6850" size="0.120"/>
  <object id="2" name="lever" color="blue" shape="box" x="0.300" y="0.110" z="0.6850" size="0.120"/>
  <object id="3" name="lever" color="yellow" shape="box" x="0.300" y="-0.020" z="0.6850" size="0.120"/>
  <object id="4" name="lever" color="blue" shape="box" x="0.300" y="-0.150" z="0.6850" size="0.120"/>
  <object id="5" name="lever" color="yellow" shape="box" x="0.300" y="-0.280" z="0.6850" size="0.120"/>
  <object id="6" name="cog" color="black" shape="cylinder" x="0.450" y="0.230" z="0.6850" size="0.120"/>
  <object id="7" name="cog" color="black" shape="cylinder" x="0.450" y="0.080" z="0.6600" size="0.070"/>
  <object id="8" name="cog" color="silver" shape="cylinder" x="0.450" y="-0.060" z="0.6600" size="0.070"/>
  <object id="9" name="crank" color="silver" shape="box" x="0.450" y="-0.220" z="0.7100" size="0.170"/>
  <object id="10" name="spoke" color="silver" shape="cylinder" x="0.600" y="0.250" z="0.7500" size="0.250"/>
  <object id="11" name="spoke" color="silver" shape="cylinder" x="0.600" y="0.150" z="0.7500" size="0.250"/>
  <object id="12" name="oil" color="green" shape="cylinder" x="0.600" y="0.000" z="0.7000" size="0.150"/>
  <object id="13" name="taillight" color="red" shape="box" x="0.600" y="-0.150" z="0.6650" size="0.080"/>
  <object id="14" name="tray" color="blue" shape="box" x="0.350" y="0.530" z="0.6500" size="0.260"/>
  <object id="15" name="box" color="black" shape="box" x="0.770" y="0.380" z="0.6500" size="0.260"/>
  <object id="16" name="box" color="black" shape="box" x="0.770" y="-0.380" z="0.6500" size="0.260"/>
  <object id="17" name="bucket" color="grey" shape="cylinder" x="0.340" y="-0.540" z="0.6500" size="0.240"/>
  <object id="18" name="cog" color="silver" shape="cylinder" x="0.340" y="0.520" z="0.6600" size="0.070"/>
  <object id="19" name="lever" color="yellow" shape="box" x="0.370" y="0.560" z="0.6850" size="0.120"/>
</semantic_map>
