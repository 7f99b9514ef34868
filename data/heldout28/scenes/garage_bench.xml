<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 28: garage workbench / hardware counter (crowded, 16 loose). Front row 5 screws silver/black/silver/silver/black; row 2 springs big red 6 / small red 7 / small silver 8, yellow tape 9; row 3 silver nails 10, 11, red tape 12, blue tape 13, black rivet 14; row 4 rivets grey 15 / silver 16. TWO GREY BINS front left (17) and front right (18); red box back left (19) holding a silver screw 21 and a small red spring 22; blue tray back right (20). -->
<semantic_map frame="robot">
  <object id="1" name="screw" color="silver" shape="cylinder" x="0.290" y="0.260" z="0.6500" size="0.050"/>
  <object id="2" name="screw" color="black" shape="cylinder" x="0.290" y="0.130" z="0.6500" size="0.050"/>
  <object id="3" name="screw" color="silver" shape="cylinder" x="0.290" y="0.000" z="0.6500" size="0.050"/>
  <object id="4" name="screw" color="silver" shape="cylinder" x="0.290" y="-0.130" z="0.6500" size="0.050"/>
  <object id="5" name="screw" color="black" shape="cylinder" x="0.290" y="-0.260" z="0.6500" size="0.050"/>
  <object id="6" name="spring" color="red" shape="cylinder" x="0.420" y="0.240" z="0.6700" size="0.090"/>
  <object id="7" name="spring" color="red" shape="cylinder" x="0.420" y="0.100" z="0.6525" size="0.055"/>
  <object id="8" name="spring" color="silver" shape="cylinder" x="0.420" y="-0.040" z="0.6525" size="0.055"/>
  <object id="9" name="tape" color="yellow" shape="cylinder" x="0.420" y="-0.190" z="0.6750" size="0.100"/>
  <object id="10" name="nail" color="silver" shape="cylinder" x="0.550" y="0.230" z="0.6600" size="0.070"/>
  <object id="11" name="nail" color="silver" shape="cylinder" x="0.550" y="0.090" z="0.6600" size="0.070"/>
  <object id="12" name="tape" color="red" shape="cylinder" x="0.550" y="-0.050" z="0.6750" size="0.100"/>
  <object id="13" name="tape" color="blue" shape="cylinder" x="0.550" y="-0.190" z="0.6750" size="0.100"/>
  <object id="14" name="rivet" color="black" shape="cylinder" x="0.550" y="-0.330" z="0.6450" size="0.040"/>
  <object id="15" name="rivet" color="grey" shape="cylinder" x="0.690" y="0.080" z="0.6450" size="0.040"/>
  <object id="16" name="rivet" color="silver" shape="cylinder" x="0.690" y="-0.080" z="0.6450" size="0.040"/>
  <object id="17" name="bin" color="grey" shape="box" x="0.330" y="0.560" z="0.6500" size="0.240"/>
  <object id="18" name="bin" color="grey" shape="box" x="0.330" y="-0.560" z="0.6500" size="0.240"/>
  <object id="19" name="box" color="red" shape="box" x="0.772" y="0.418" z="0.6500" size="0.260"/>
  <object id="20" name="tray" color="blue" shape="box" x="0.790" y="-0.380" z="0.6500" size="0.280"/>
  <object id="21" name="screw" color="silver" shape="cylinder" x="0.752" y="0.398" z="0.6500" size="0.050"/>
  <object id="22" name="spring" color="red" shape="cylinder" x="0.792" y="0.458" z="0.6525" size="0.055"/>
</semantic_map>
