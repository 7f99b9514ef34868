<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 29: dental clinic instrument tray (en). Front row 5 cartridges red/red/blue/red/yellow; row 2 cups big white 6 / small white 7 / small blue 8, silver scalers 9, 10; row 3 silver mirrors 11, 12, 13, blue bib 14; row 4 wedges green 15 / yellow 16. TWO WHITE TRAYS at the back, left (17, holding a mirror 22) and right (18, empty); silver bowl (kidney dish) front left (19, holding a blue cartridge 21); blue box front right (20). -->
<semantic_map frame="robot">
  <object id="1" name="cartridge" color="red" shape="cylinder" x="0.290" y="0.270" z="0.6500" size="0.050"/>
  <object id="2" name="cartridge" color="red" shape="cylinder" x="0.290" y="0.145" z="0.6500" size="0.050"/>
  <object id="3" name="cartridge" color="blue" shape="cylinder" x="0.290" y="0.015" z="0.6500" size="0.050"/>
  <object id="4" name="cartridge" color="red" shape="cylinder" x="0.290" y="-0.110" z="0.6500" size="0.050"/>
  <object id="5" name="cartridge" color="yellow" shape="cylinder" x="0.290" y="-0.240" z="0.6500" size="0.050"/>
  <object id="6" name="cup" color="white" shape="cylinder" x="0.440" y="0.240" z="0.6800" size="0.110"/>
  <object id="7" name="cup" color="white" shape="cylinder" x="0.440" y="0.100" z="0.6600" size="0.070"/>
  <object id="8" name="cup" color="blue" shape="cylinder" x="0.440" y="-0.040" z="0.6600" size="0.070"/>
  <object id="9" name="scaler" color="silver" shape="box" x="0.440" y="-0.190" z="0.7000" size="0.150"/>
  <object id="10" name="scaler" color="silver" shape="box" x="0.440" y="-0.330" z="0.7000" size="0.150"/>
  <object id="11" name="mirror" color="silver" shape="cylinder" x="0.590" y="0.200" z="0.6850" size="0.120"/>
  <object id="12" name="mirror" color="silver" shape="cylinder" x="0.590" y="0.060" z="0.6850" size="0.120"/>
  <object id="13" name="mirror" color="silver" shape="cylinder" x="0.590" y="-0.080" z="0.6850" size="0.120"/>
  <object id="14" name="bib" color="blue" shape="box" x="0.590" y="-0.240" z="0.7250" size="0.200"/>
  <object id="15" name="wedge" color="green" shape="box" x="0.720" y="0.080" z="0.6400" size="0.030"/>
  <object id="16" name="wedge" color="yellow" shape="box" x="0.720" y="-0.060" z="0.6400" size="0.030"/>
  <object id="17" name="tray" color="white" shape="box" x="0.780" y="0.430" z="0.6500" size="0.280"/>
  <object id="18" name="tray" color="white" shape="box" x="0.780" y="-0.460" z="0.6500" size="0.280"/>
  <object id="19" name="bowl" color="silver" shape="cylinder" x="0.340" y="0.520" z="0.6500" size="0.220"/>
  <object id="20" name="box" color="blue" shape="box" x="0.360" y="-0.540" z="0.6500" size="0.240"/>
  <object id="21" name="cartridge" color="blue" shape="cylinder" x="0.320" y="0.500" z="0.6500" size="0.050"/>
  <object id="22" name="mirror" color="silver" shape="cylinder" x="0.800" y="0.450" z="0.6850" size="0.120"/>
</semantic_map>
