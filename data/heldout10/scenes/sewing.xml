<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="button" color="red" shape="cylinder" x="0.300" y="0.180" z="0.640" size="0.030"/>
  <object id="2" name="button" color="white" shape="cylinder" x="0.300" y="0.100" z="0.640" size="0.030"/>
  <object id="3" name="button" color="red" shape="cylinder" x="0.300" y="0.020" z="0.640" size="0.030"/>
  <object id="4" name="button" color="black" shape="cylinder" x="0.300" y="-0.060" z="0.640" size="0.030"/>
  <object id="5" name="button" color="white" shape="cylinder" x="0.300" y="-0.140" z="0.640" size="0.030"/>
  <object id="6" name="spool" color="blue" shape="cylinder" x="0.450" y="0.200" z="0.660" size="0.070"/>
  <object id="7" name="spool" color="blue" shape="cylinder" x="0.450" y="0.100" z="0.647" size="0.045"/>
  <object id="8" name="spool" color="red" shape="cylinder" x="0.450" y="0.000" z="0.647" size="0.045"/>
  <object id="9" name="thimble" color="silver" shape="cylinder" x="0.450" y="-0.100" z="0.637" size="0.025"/>
  <object id="10" name="ribbon" color="pink" shape="box" x="0.600" y="0.150" z="0.685" size="0.120"/>
  <object id="11" name="ribbon" color="purple" shape="box" x="0.600" y="0.050" z="0.685" size="0.120"/>
  <object id="12" name="scissors" color="silver" shape="box" x="0.600" y="-0.070" z="0.705" size="0.160"/>
  <object id="13" name="box" color="white" shape="box" x="0.350" y="-0.330" z="0.650" size="0.240"/>
  <object id="14" name="tray" color="white" shape="box" x="0.650" y="-0.300" z="0.650" size="0.260"/>
  <object id="15" name="basket" color="brown" shape="box" x="0.550" y="0.380" z="0.650" size="0.260"/>
  <object id="16" name="button" color="red" shape="cylinder" x="0.550" y="0.400" z="0.640" size="0.030"/>
  <object id="17" name="spool" color="yellow" shape="cylinder" x="0.530" y="0.360" z="0.647" size="0.045"/>
</semantic_map>
