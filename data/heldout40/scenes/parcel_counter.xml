<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 40: post-office parcel counter. Front row 4 postcards blue/white/blue/yellow; row 2 parcels big brown 5 / small brown 6 / small white 7, yellow mailer 8; row 3 white letters 9, 10, brown clipboard 11. TWO GREY TRAYS on the right at the same y, front (12) and back (13), both empty; brown box front left (14) holding a small white parcel 16; yellow basket back left (15) holding a white letter 17 and a yellow postcard 18. -->
<semantic_map frame="robot">
  <object id="1" name="postcard" color="blue" shape="box" x="0.300" y="0.270" z="0.7000" size="0.150"/>
  <object id="2" name="postcard" color="white" shape="box" x="0.300" y="0.130" z="0.7000" size="0.150"/>
  <object id="3" name="postcard" color="blue" shape="box" x="0.300" y="-0.010" z="0.7000" size="0.150"/>
  <object id="4" name="postcard" color="yellow" shape="box" x="0.300" y="-0.150" z="0.7000" size="0.150"/>
  <object id="5" name="parcel" color="brown" shape="box" x="0.450" y="0.250" z="0.7350" size="0.220"/>
  <object id="6" name="parcel" color="brown" shape="box" x="0.450" y="0.060" z="0.6850" size="0.120"/>
  <object id="7" name="parcel" color="white" shape="box" x="0.450" y="-0.100" z="0.6850" size="0.120"/>
  <object id="8" name="mailer" color="yellow" shape="box" x="0.450" y="-0.260" z="0.7150" size="0.180"/>
  <object id="9" name="letter" color="white" shape="box" x="0.610" y="0.200" z="0.6800" size="0.110"/>
  <object id="10" name="letter" color="white" shape="box" x="0.610" y="0.060" z="0.6800" size="0.110"/>
  <object id="11" name="clipboard" color="brown" shape="box" x="0.610" y="-0.100" z="0.7500" size="0.250"/>
  <object id="12" name="tray" color="grey" shape="box" x="0.330" y="-0.520" z="0.6500" size="0.260"/>
  <object id="13" name="tray" color="grey" shape="box" x="0.760" y="-0.520" z="0.6500" size="0.260"/>
  <object id="14" name="box" color="brown" shape="box" x="0.360" y="0.530" z="0.6500" size="0.260"/>
  <object id="15" name="basket" color="yellow" shape="box" x="0.780" y="0.420" z="0.6500" size="0.280"/>
  <object id="16" name="parcel" color="white" shape="box" x="0.370" y="0.540" z="0.6850" size="0.120"/>
  <object id="17" name="letter" color="white" shape="box" x="0.760" y="0.400" z="0.6800" size="0.110"/>
  <object id="18" name="postcard" color="yellow" shape="box" x="0.800" y="0.450" z="0.7000" size="0.150"/>
</semantic_map>
