<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 26: bicycle workshop bench, crowded (17 loose). Front row 5 valves silver/black/silver/silver/red; row 2 pedals big black 6 / small black 7 / small silver 8, bells yellow 9 / silver 10; row 3 sprockets big 11 / small 12 (silver), black chain 13, grips red 14 / black 15; back row black pump 16, brown saddle 17. THREE GREY BINS: front left 18, front right 19, back left 20; black box back right 21 holding a silver valve 22 and a black grip 23. -->
<semantic_map frame="robot">
  <object id="1" name="valve" color="silver" shape="cylinder" x="0.285" y="0.250" z="0.6450" size="0.040"/>
  <object id="2" name="valve" color="black" shape="cylinder" x="0.285" y="0.130" z="0.6450" size="0.040"/>
  <object id="3" name="valve" color="silver" shape="cylinder" x="0.285" y="0.010" z="0.6450" size="0.040"/>
  <object id="4" name="valve" color="silver" shape="cylinder" x="0.285" y="-0.110" z="0.6450" size="0.040"/>
  <object id="5" name="valve" color="red" shape="cylinder" x="0.285" y="-0.230" z="0.6450" size="0.040"/>
  <object id="6" name="pedal" color="black" shape="box" x="0.430" y="0.240" z="0.6800" size="0.110"/>
  <object id="7" name="pedal" color="black" shape="box" x="0.430" y="0.100" z="0.6600" size="0.070"/>
  <object id="8" name="pedal" color="silver" shape="box" x="0.430" y="-0.040" z="0.6600" size="0.070"/>
  <object id="9" name="bell" color="yellow" shape="cylinder" x="0.430" y="-0.180" z="0.6575" size="0.065"/>
  <object id="10" name="bell" color="silver" shape="cylinder" x="0.430" y="-0.310" z="0.6575" size="0.065"/>
  <object id="11" name="sprocket" color="silver" shape="cylinder" x="0.575" y="0.230" z="0.6900" size="0.130"/>
  <object id="12" name="sprocket" color="silver" shape="cylinder" x="0.575" y="0.090" z="0.6675" size="0.085"/>
  <object id="13" name="chain" color="black" shape="box" x="0.575" y="-0.050" z="0.7150" size="0.180"/>
  <object id="14" name="grip" color="red" shape="cylinder" x="0.575" y="-0.190" z="0.6800" size="0.110"/>
  <object id="15" name="grip" color="black" shape="cylinder" x="0.575" y="-0.320" z="0.6800" size="0.110"/>
  <object id="16" name="pump" color="black" shape="cylinder" x="0.705" y="0.120" z="0.7550" size="0.260"/>
  <object id="17" name="saddle" color="brown" shape="box" x="0.705" y="-0.100" z="0.7450" size="0.240"/>
  <object id="18" name="bin" color="grey" shape="cylinder" x="0.360" y="0.560" z="0.6500" size="0.240"/>
  <object id="19" name="bin" color="grey" shape="cylinder" x="0.360" y="-0.575" z="0.6500" size="0.240"/>
  <object id="20" name="bin" color="grey" shape="cylinder" x="0.790" y="0.430" z="0.6500" size="0.240"/>
  <object id="21" name="box" color="black" shape="box" x="0.790" y="-0.400" z="0.6500" size="0.260"/>
  <object id="22" name="valve" color="silver" shape="cylinder" x="0.770" y="-0.380" z="0.6450" size="0.040"/>
  <object id="23" name="grip" color="black" shape="cylinder" x="0.820" y="-0.430" z="0.6800" size="0.110"/>
</semantic_map>
