"""Writes the five maps of blind set 46 (photo tables). Objects at z = 0.625 + size/2, containers at z = 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONT = {"box", "basket", "tray", "bin", "bowl", "bucket", "盒子", "篮子", "托盘", "碗", "桶"}
SHAPE = {"battery": "cylinder", "lens": "cylinder", "strap": "box", "card": "box", "filter": "cylinder",
         "cap": "cylinder", "film": "cylinder", "bottle": "cylinder", "timer": "box", "clip": "box",
         "thermometer": "cylinder", "cable": "box", "flash": "box", "tripod": "box",
         "胶卷": "cylinder", "镜头": "cylinder", "相机带": "box", "存储卡": "box", "滤镜": "cylinder",
         "电池": "cylinder", "相框": "box", "相册": "box", "镜头盖": "cylinder", "遥控器": "box"}
SCENES = {
 "photo_desk": ("a photographer's gear desk. Front row 5 batteries silver 1 / black 2 / silver 3 / black 4 / black 5; row 2 lenses big black 6 / small black 7 / small white 8, red strap 9; row 3 cards blue 10 / red 11 / blue 12, silver filter 13; back row caps black 14 / white 15. TWO GREY BOXES at the back, same x, left 16 / right 17; black tray front left 18 holding a silver battery 20 and a blue card 21; red basket front right 19.", [
  ("battery","silver",0.300,0.240,0.050),("battery","black",0.300,0.130,0.050),("battery","silver",0.300,0.020,0.050),
  ("battery","black",0.300,-0.090,0.050),("battery","black",0.300,-0.200,0.050),
  ("lens","black",0.450,0.220,0.100),("lens","black",0.450,0.080,0.060),("lens","white",0.450,-0.050,0.060),("strap","red",0.450,-0.180,0.090),
  ("card","blue",0.600,0.200,0.035),("card","red",0.600,0.080,0.035),("card","blue",0.600,-0.040,0.035),("filter","silver",0.600,-0.160,0.070),
  ("cap","black",0.740,0.050,0.055),("cap","white",0.740,-0.100,0.055),
  ("box","grey",0.840,0.350,0.220),("box","grey",0.840,-0.350,0.220),("tray","black",0.330,0.480,0.200),("basket","red",0.320,-0.460,0.220),
  ("battery","silver",0.330,0.480,0.050),("card","blue",0.360,0.450,0.035)]),
 "darkroom_bench": ("a darkroom bench. Front row 4 films yellow 1 / black 2 / yellow 3 / yellow 4; row 2 bottles big brown 5 / small brown 6 / small white 7, red timer 8; row 3 clips red 9 / red 10 / black 11, grey thermometer 12. TWO WHITE TRAYS on a diagonal, front left 13 / back right 14; black box back left 15 holding a yellow film 17 and a red clip 18; blue bin front right 16.", [
  ("film","yellow",0.310,0.210,0.040),("film","black",0.310,0.090,0.040),("film","yellow",0.310,-0.030,0.040),("film","yellow",0.310,-0.150,0.040),
  ("bottle","brown",0.470,0.250,0.140),("bottle","brown",0.470,0.110,0.080),("bottle","white",0.470,-0.030,0.080),("timer","red",0.470,-0.170,0.070),
  ("clip","red",0.620,0.180,0.040),("clip","red",0.620,0.060,0.040),("clip","black",0.620,-0.060,0.040),("thermometer","grey",0.620,-0.190,0.150),
  ("tray","white",0.330,0.470,0.220),("tray","white",0.800,-0.380,0.220),("box","black",0.800,0.360,0.200),("bin","blue",0.320,-0.440,0.220),
  ("film","yellow",0.800,0.360,0.040),("clip","red",0.820,0.330,0.040)]),
 "studio_shelf": ("a photo studio's prop table. Front row 4 cables black 1 / white 2 / black 3 / grey 4; row 2 of six: flashes big black 5 / small black 6 / small white 7, straps red 8 / blue 9, grey tripod 10; row 3 filters red 11 / grey 12 / red 13, black strap 14. THREE BROWN BASKETS in a line at the back, left 15 (holding a red filter 19 and a grey cable 20), middle 16 (holding a small white flash 21), right 17 (empty); white box front left 18.", [
  ("cable","black",0.300,0.210,0.060),("cable","white",0.300,0.100,0.060),("cable","black",0.300,-0.010,0.060),("cable","grey",0.300,-0.120,0.060),
  ("flash","black",0.460,0.300,0.110),("flash","black",0.460,0.180,0.070),("flash","white",0.460,0.060,0.070),
  ("strap","red",0.460,-0.060,0.090),("strap","blue",0.460,-0.180,0.090),("tripod","grey",0.460,-0.300,0.160),
  ("filter","red",0.600,0.150,0.060),("filter","grey",0.600,0.030,0.060),("filter","red",0.600,-0.100,0.060),("strap","black",0.600,-0.210,0.090),
  ("basket","brown",0.820,0.400,0.200),("basket","brown",0.820,0.000,0.200),("basket","brown",0.820,-0.400,0.200),("box","white",0.320,0.460,0.200),
  ("filter","red",0.820,0.400,0.060),("cable","grey",0.840,0.370,0.060),("flash","white",0.820,0.005,0.070)]),
 "zh_zhaoxiangguan": ("照相馆的柜台（中文值）. 前排 5 个胶卷 黄1/黄2/黑3/黄4/黑5; 第二排 镜头 大黑6/小黑7/小白8, 红相机带9; 第三排 存储卡 蓝10/红11/蓝12, 银滤镜13. 两个蓝篮子在前面 同一个x, 左14/右15; 红盒子左后16 里有黄胶卷18和蓝存储卡19; 白托盘右后17.", [
  ("胶卷","黄",0.300,0.260,0.040),("胶卷","黄",0.300,0.150,0.040),("胶卷","黑",0.300,0.040,0.040),("胶卷","黄",0.300,-0.070,0.040),("胶卷","黑",0.300,-0.180,0.040),
  ("镜头","黑",0.460,0.250,0.100),("镜头","黑",0.460,0.110,0.060),("镜头","白",0.460,-0.030,0.060),("相机带","红",0.460,-0.170,0.090),
  ("存储卡","蓝",0.615,0.210,0.035),("存储卡","红",0.615,0.090,0.035),("存储卡","蓝",0.615,-0.030,0.035),("滤镜","银",0.615,-0.150,0.070),
  ("篮子","蓝",0.320,0.470,0.200),("篮子","蓝",0.320,-0.440,0.200),("盒子","红",0.820,0.360,0.200),("托盘","白",0.820,-0.360,0.200),
  ("胶卷","黄",0.820,0.360,0.040),("存储卡","蓝",0.840,0.330,0.035)]),
 "zh_chongyindian": ("冲印店的桌子（中文值）. 前排 5 个电池 银1/银2/黑3/银4/黑5; 第二排 相框 大红6/小红7/小白8, 黄相册9; 第三排 镜头盖 黑10/白11/黑12, 黑遥控器13. 两个黄篮子在右边 同一个y, 前14/后15; 绿盒子左前16 里有银电池18和黑镜头盖19; 白托盘左后17.", [
  ("电池","银",0.300,0.220,0.050),("电池","银",0.300,0.110,0.050),("电池","黑",0.300,0.000,0.050),("电池","银",0.300,-0.110,0.050),("电池","黑",0.300,-0.220,0.050),
  ("相框","红",0.460,0.240,0.160),("相框","红",0.460,0.070,0.100),("相框","白",0.460,-0.090,0.100),("相册","黄",0.460,-0.250,0.140),
  ("镜头盖","黑",0.640,0.180,0.055),("镜头盖","白",0.640,0.060,0.055),("镜头盖","黑",0.640,-0.060,0.055),("遥控器","黑",0.640,-0.180,0.080),
  ("篮子","黄",0.340,-0.460,0.200),("篮子","黄",0.780,-0.460,0.200),("盒子","绿",0.320,0.460,0.200),("托盘","白",0.800,0.400,0.200),
  ("电池","银",0.320,0.460,0.050),("镜头盖","黑",0.340,0.430,0.055)]),
}
def main():
    os.makedirs(OUT, exist_ok=True)
    for name, (desc, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- blind set 46: {desc} -->", '<semantic_map frame="robot">']
        for i, (n, c, x, y, s) in enumerate(objs, 1):
            z = 0.650 if n in CONT else 0.625 + s / 2
            shape = "box" if n in CONT else SHAPE[n]
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{shape}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
        lines.append("</semantic_map>")
        open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8").write("\n".join(lines) + "\n")
if __name__ == "__main__":
    main()
