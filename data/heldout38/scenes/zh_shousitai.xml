<?xml version="1.0" encoding="utf-8"?>
<!-- blind set 38: sushi preparation counter (Chinese values). Front row 5 寿司 橙/红/白/红/红; row 2 三文鱼 大 6 / 小 7 (橙), 红金枪鱼 8, 黄玉子烧 9; row 3 手卷 大 10 / 小 11 (绿), 绿芥末 12, 白饭勺 13; back row 粉姜片 14, 15. 两个黑托盘，左前 (16)、右前 (17); 棕色桶 back left (18) holding a 红寿司 20 and a 小三文鱼 21; 绿碗 back right (19). -->
<semantic_map frame="robot">
  <object id="1" name="寿司" color="橙色" shape="box" x="0.300" y="0.260" z="0.6550" size="0.060"/>
  <object id="2" name="寿司" color="红色" shape="box" x="0.300" y="0.130" z="0.6550" size="0.060"/>
  <object id="3" name="寿司" color="白色" shape="box" x="0.300" y="0.000" z="0.6550" size="0.060"/>
  <object id="4" name="寿司" color="红色" shape="box" x="0.300" y="-0.130" z="0.6550" size="0.060"/>
  <object id="5" name="寿司" color="红色" shape="box" x="0.300" y="-0.260" z="0.6550" size="0.060"/>
  <object id="6" name="三文鱼" color="橙色" shape="box" x="0.450" y="0.240" z="0.6950" size="0.140"/>
  <object id="7" name="三文鱼" color="橙色" shape="box" x="0.450" y="0.090" z="0.6700" size="0.090"/>
  <object id="8" name="金枪鱼" color="红色" shape="box" x="0.450" y="-0.050" z="0.6700" size="0.090"/>
  <object id="9" name="玉子烧" color="黄色" shape="box" x="0.450" y="-0.200" z="0.6750" size="0.100"/>
  <object id="10" name="手卷" color="绿色" shape="cylinder" x="0.610" y="0.230" z="0.6900" size="0.130"/>
  <object id="11" name="手卷" color="绿色" shape="cylinder" x="0.610" y="0.080" z="0.6650" size="0.080"/>
  <object id="12" name="芥末" color="绿色" shape="sphere" x="0.610" y="-0.050" z="0.6550" size="0.060"/>
  <object id="13" name="饭勺" color="白色" shape="box" x="0.610" y="-0.200" z="0.7150" size="0.180"/>
  <object id="14" name="姜片" color="粉色" shape="box" x="0.760" y="0.100" z="0.6550" size="0.060"/>
  <object id="15" name="姜片" color="粉色" shape="box" x="0.760" y="-0.040" z="0.6550" size="0.060"/>
  <object id="16" name="托盘" color="黑色" shape="box" x="0.330" y="0.520" z="0.6500" size="0.240"/>
  <object id="17" name="托盘" color="黑色" shape="box" x="0.330" y="-0.520" z="0.6500" size="0.240"/>
  <object id="18" name="桶" color="棕色" shape="cylinder" x="0.780" y="0.440" z="0.6500" size="0.300"/>
  <object id="19" name="碗" color="绿色" shape="cylinder" x="0.780" y="-0.440" z="0.6500" size="0.200"/>
  <object id="20" name="寿司" color="红色" shape="box" x="0.760" y="0.420" z="0.6550" size="0.060"/>
  <object id="21" name="三文鱼" color="橙色" shape="box" x="0.810" y="0.480" z="0.6700" size="0.090"/>
</semantic_map>
