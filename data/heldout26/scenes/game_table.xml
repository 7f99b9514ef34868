<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 26: board-game table. Front row 6 pawns white/black/white/white/black/white (even: no middle pawn); row 2 meeples red/blue/red/yellow/red; row 3 rooks big black 12 / small black 13 / small white 14, an orange (fruit) 15; back row tokens orange 16 / orange 17 / green 18. TWO BROWN BOXES front left 19 (holding a white pawn 23 and an orange token 24) and front right 20 (empty); white bowl back left 21; black tray back right 22. -->
<semantic_map frame="robot">
  <object id="1" name="pawn" color="white" shape="cylinder" x="0.300" y="0.275" z="0.6475" size="0.045"/>
  <object id="2" name="pawn" color="black" shape="cylinder" x="0.300" y="0.165" z="0.6475" size="0.045"/>
  <object id="3" name="pawn" color="white" shape="cylinder" x="0.300" y="0.055" z="0.6475" size="0.045"/>
  <object id="4" name="pawn" color="white" shape="cylinder" x="0.300" y="-0.055" z="0.6475" size="0.045"/>
  <object id="5" name="pawn" color="black" shape="cylinder" x="0.300" y="-0.165" z="0.6475" size="0.045"/>
  <object id="6" name="pawn" color="white" shape="cylinder" x="0.300" y="-0.275" z="0.6475" size="0.045"/>
  <object id="7" name="meeple" color="red" shape="box" x="0.445" y="0.240" z="0.6450" size="0.040"/>
  <object id="8" name="meeple" color="blue" shape="box" x="0.445" y="0.120" z="0.6450" size="0.040"/>
  <object id="9" name="meeple" color="red" shape="box" x="0.445" y="0.000" z="0.6450" size="0.040"/>
  <object id="10" name="meeple" color="yellow" shape="box" x="0.445" y="-0.120" z="0.6450" size="0.040"/>
  <object id="11" name="meeple" color="red" shape="box" x="0.445" y="-0.240" z="0.6450" size="0.040"/>
  <object id="12" name="rook" color="black" shape="cylinder" x="0.590" y="0.220" z="0.6700" size="0.090"/>
  <object id="13" name="rook" color="black" shape="cylinder" x="0.590" y="0.090" z="0.6550" size="0.060"/>
  <object id="14" name="rook" color="white" shape="cylinder" x="0.590" y="-0.040" z="0.6550" size="0.060"/>
  <object id="15" name="orange" color="orange" shape="sphere" x="0.590" y="-0.190" z="0.6625" size="0.075"/>
  <object id="16" name="token" color="orange" shape="cylinder" x="0.720" y="0.120" z="0.6400" size="0.030"/>
  <object id="17" name="token" color="orange" shape="cylinder" x="0.720" y="0.000" z="0.6400" size="0.030"/>
  <object id="18" name="token" color="green" shape="cylinder" x="0.720" y="-0.120" z="0.6400" size="0.030"/>
  <object id="19" name="box" color="brown" shape="box" x="0.330" y="0.565" z="0.6500" size="0.240"/>
  <object id="20" name="box" color="brown" shape="box" x="0.330" y="-0.570" z="0.6500" size="0.240"/>
  <object id="21" name="bowl" color="white" shape="cylinder" x="0.790" y="0.400" z="0.6500" size="0.180"/>
  <object id="22" name="tray" color="black" shape="box" x="0.790" y="-0.420" z="0.6500" size="0.280"/>
  <object id="23" name="pawn" color="white" shape="cylinder" x="0.310" y="0.540" z="0.6475" size="0.045"/>
  <object id="24" name="token" color="orange" shape="cylinder" x="0.350" y="0.600" z="0.6400" size="0.030"/>
</semantic_map>
