<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 16: Pharmacy counter: front row of 4 droppers (brown, blue, brown, brown; one size); row 2 ointments big white 5 / small white 6 / small green 7, big brown syrup 8; small brown syrup 9 behind it; sachets orange/yellow, red lozenge; black brace at the back. White basket (left), blue basket (right, a blue dropper 17 inside), green tray (back right, a small white ointment 18 inside). -->
<semantic_map frame="robot">
  <object id="1" name="dropper" color="brown" shape="cylinder" x="0.300" y="0.200" z="0.6700" size="0.090"/>
  <object id="2" name="dropper" color="blue" shape="cylinder" x="0.300" y="0.100" z="0.6700" size="0.090"/>
  <object id="3" name="dropper" color="brown" shape="cylinder" x="0.300" y="-0.040" z="0.6700" size="0.090"/>
  <object id="4" name="dropper" color="brown" shape="cylinder" x="0.300" y="-0.160" z="0.6700" size="0.090"/>
  <object id="5" name="ointment" color="white" shape="cylinder" x="0.440" y="0.220" z="0.6900" size="0.130"/>
  <object id="6" name="ointment" color="white" shape="cylinder" x="0.440" y="0.090" z="0.6650" size="0.080"/>
  <object id="7" name="ointment" color="green" shape="cylinder" x="0.440" y="-0.040" z="0.6650" size="0.080"/>
  <object id="8" name="syrup" color="brown" shape="cylinder" x="0.440" y="-0.180" z="0.7000" size="0.150"/>
  <object id="9" name="syrup" color="brown" shape="cylinder" x="0.600" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="sachet" color="orange" shape="box" x="0.600" y="0.200" z="0.6600" size="0.070"/>
  <object id="11" name="sachet" color="yellow" shape="box" x="0.600" y="0.070" z="0.6600" size="0.070"/>
  <object id="12" name="lozenge" color="red" shape="box" x="0.600" y="-0.050" z="0.6500" size="0.050"/>
  <object id="13" name="brace" color="black" shape="box" x="0.720" y="0.100" z="0.7150" size="0.180"/>
  <object id="14" name="basket" color="white" shape="box" x="0.410" y="0.455" z="0.6500" size="0.280"/>
  <object id="15" name="basket" color="blue" shape="box" x="0.420" y="-0.480" z="0.6500" size="0.280"/>
  <object id="16" name="tray" color="green" shape="box" x="0.800" y="-0.100" z="0.6500" size="0.260"/>
  <object id="17" name="dropper" color="blue" shape="cylinder" x="0.430" y="-0.470" z="0.6700" size="0.090"/>
  <object id="18" name="ointment" color="white" shape="cylinder" x="0.790" y="-0.080" z="0.6650" size="0.080"/>
</semantic_map>
