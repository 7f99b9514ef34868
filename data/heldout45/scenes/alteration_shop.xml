<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 45: alteration shop. Front row 4 scraps pink/blue/pink/grey (even; two pinks); row 2 spools big pink 5 / small pink 6 / small grey 7, thimbles gold 8 / silver 9, blue pincushion 10; row 3 buttons pink 11 / blue 12 / pink 13, silver scissors 14. THREE BROWN BASKETS in a line at the back, left (15, holding a pink button 19 and a grey scrap 20), middle (16, holding a silver thimble 21) and right (17, empty); pink box front left (18), empty. -->
<semantic_map frame="robot">
  <object id="1" name="scrap" color="pink" shape="box" x="0.300" y="0.240" z="0.6850" size="0.120"/>
  <object id="2" name="scrap" color="blue" shape="box" x="0.300" y="0.100" z="0.6850" size="0.120"/>
  <object id="3" name="scrap" color="pink" shape="box" x="0.300" y="-0.040" z="0.6850" size="0.120"/>
  <object id="4" name="scrap" color="grey" shape="box" x="0.300" y="-0.180" z="0.6850" size="0.120"/>
  <object id="5" name="spool" color="pink" shape="cylinder" x="0.450" y="0.240" z="0.6625" size="0.075"/>
  <object id="6" name="spool" color="pink" shape="cylinder" x="0.450" y="0.130" z="0.6475" size="0.045"/>
  <object id="7" name="spool" color="grey" shape="cylinder" x="0.450" y="0.030" z="0.6475" size="0.045"/>
  <object id="8" name="thimble" color="gold" shape="cylinder" x="0.450" y="-0.070" z="0.6375" size="0.025"/>
  <object id="9" name="thimble" color="silver" shape="cylinder" x="0.450" y="-0.160" z="0.6375" size="0.025"/>
  <object id="10" name="pincushion" color="blue" shape="sphere" x="0.450" y="-0.270" z="0.6650" size="0.080"/>
  <object id="11" name="button" color="pink" shape="cylinder" x="0.590" y="0.150" z="0.6400" size="0.030"/>
  <object id="12" name="button" color="blue" shape="cylinder" x="0.590" y="0.040" z="0.6400" size="0.030"/>
  <object id="13" name="button" color="pink" shape="cylinder" x="0.590" y="-0.070" z="0.6400" size="0.030"/>
  <object id="14" name="scissors" color="silver" shape="box" x="0.590" y="-0.230" z="0.7250" size="0.200"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.790" y="0.400" z="0.6500" size="0.240"/>
  <object id="16" name="basket" color="brown" shape="box" x="0.790" y="0.000" z="0.6500" size="0.240"/>
  <object id="17" name="basket" color="brown" shape="box" x="0.790" y="-0.400" z="0.6500" size="0.240"/>
  <object id="18" name="box" color="pink" shape="box" x="0.345" y="0.510" z="0.6500" size="0.220"/>
  <object id="19" name="button" color="pink" shape="cylinder" x="0.775" y="0.420" z="0.6400" size="0.030"/>
  <object id="20" name="scrap" color="grey" shape="box" x="0.805" y="0.375" z="0.6850" size="0.120"/>
  <object id="21" name="thimble" color="silver" shape="cylinder" x="0.790" y="0.015" z="0.6375" size="0.025"/>
</semantic_map>
