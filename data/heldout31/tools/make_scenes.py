"""Write the five blind-31 maps (objects at z = 0.625 + size/2, containers at z = 0.650)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}

# id, name, color, shape, x, y, size
SCENES = {
 "greenhouse_bench": ("blind set 31: greenhouse potting bench, crowded (16 loose). Front row 5 plant tags "
   "white/yellow/white/green/yellow; row 2 geraniums big red 6 / small red 7 / small pink 8, red pruner 9; "
   "row 3 brown pellets 10, 11, green cane, white mister, orange begonia; row 4 basil green 15 / purple 16. "
   "Brown box front left (17); TWO BLACK TRAYS on the right at the same y, front (18) and back (19); "
   "green bucket back left (20) holding a white tag 21 and a brown pellet 22.", [
  (1, "tag", "white", "box", 0.290, 0.250, 0.070),
  (2, "tag", "yellow", "box", 0.290, 0.125, 0.070),
  (3, "tag", "white", "box", 0.290, 0.000, 0.070),
  (4, "tag", "green", "box", 0.290, -0.125, 0.070),
  (5, "tag", "yellow", "box", 0.290, -0.250, 0.070),
  (6, "geranium", "red", "sphere", 0.440, 0.230, 0.180),
  (7, "geranium", "red", "sphere", 0.440, 0.080, 0.110),
  (8, "geranium", "pink", "sphere", 0.440, -0.070, 0.110),
  (9, "pruner", "red", "box", 0.440, -0.220, 0.150),
  (10, "pellet", "brown", "cylinder", 0.590, 0.250, 0.040),
  (11, "pellet", "brown", "cylinder", 0.590, 0.130, 0.040),
  (12, "cane", "green", "cylinder", 0.590, 0.000, 0.200),
  (13, "mister", "white", "cylinder", 0.590, -0.140, 0.200),
  (14, "begonia", "orange", "sphere", 0.590, -0.290, 0.160),
  (15, "basil", "green", "sphere", 0.730, 0.100, 0.150),
  (16, "basil", "purple", "sphere", 0.730, -0.060, 0.150),
  (17, "box", "brown", "box", 0.330, 0.555, 0.240),
  (18, "tray", "black", "box", 0.360, -0.530, 0.280),
  (19, "tray", "black", "box", 0.740, -0.530, 0.280),
  (20, "bucket", "green", "cylinder", 0.760, 0.440, 0.260),
  (21, "tag", "white", "box", 0.740, 0.420, 0.070),
  (22, "pellet", "brown", "cylinder", 0.790, 0.470, 0.040),
 ]),
 "bakery_counter": ("blind set 31: bakery counter. Front row 4 buns white/brown/white/white + an orange "
   "(fruit); row 2 brioches big yellow 6 / small yellow 7 / small brown 8, yellow lemon 9; row 3 pies "
   "orange 10 / red 11, brown churros 12, 13. TWO BROWN BASKETS at the back, left (14, holding a white "
   "bun 18 and a small yellow brioche 19) and right (15, empty); silver tray front left (16); white box "
   "front right (17).", [
  (1, "bun", "white", "sphere", 0.300, 0.210, 0.080),
  (2, "bun", "brown", "sphere", 0.300, 0.070, 0.080),
  (3, "bun", "white", "sphere", 0.300, -0.070, 0.080),
  (4, "bun", "white", "sphere", 0.300, -0.210, 0.080),
  (5, "orange", "orange", "sphere", 0.300, -0.350, 0.080),
  (6, "brioche", "yellow", "sphere", 0.450, 0.240, 0.140),
  (7, "brioche", "yellow", "sphere", 0.450, 0.090, 0.090),
  (8, "brioche", "brown", "sphere", 0.450, -0.060, 0.090),
  (9, "lemon", "yellow", "sphere", 0.450, -0.200, 0.080),
  (10, "pie", "orange", "cylinder", 0.600, 0.200, 0.200),
  (11, "pie", "red", "cylinder", 0.600, 0.000, 0.200),
  (12, "churro", "brown", "cylinder", 0.600, -0.170, 0.150),
  (13, "churro", "brown", "cylinder", 0.600, -0.300, 0.150),
  (14, "basket", "brown", "box", 0.770, 0.400, 0.260),
  (15, "basket", "brown", "box", 0.770, -0.420, 0.260),
  (16, "tray", "silver", "box", 0.330, 0.520, 0.280),
  (17, "box", "white", "box", 0.340, -0.540, 0.240),
  (18, "bun", "white", "sphere", 0.750, 0.380, 0.080),
  (19, "brioche", "yellow", "sphere", 0.800, 0.420, 0.090),
 ]),
 "sewing_table": ("blind set 31: sewing table. Front row 5 spools red/blue/red/white/red; row 2 hoops "
   "big brown 6 / small brown 7 / small white 8, silver needle 9; row 3 skeins blue/red/green, silver "
   "buckle, red swatch. TWO BROWN BASKETS on the left at the same y, front (15) and back (16); blue bowl "
   "front right (17) holding a red spool 19 and a silver buckle 20; white box back right (18).", [
  (1, "spool", "red", "cylinder", 0.280, 0.240, 0.050),
  (2, "spool", "blue", "cylinder", 0.280, 0.120, 0.050),
  (3, "spool", "red", "cylinder", 0.280, 0.000, 0.050),
  (4, "spool", "white", "cylinder", 0.280, -0.120, 0.050),
  (5, "spool", "red", "cylinder", 0.280, -0.240, 0.050),
  (6, "hoop", "brown", "cylinder", 0.430, 0.230, 0.220),
  (7, "hoop", "brown", "cylinder", 0.430, 0.040, 0.140),
  (8, "hoop", "white", "cylinder", 0.430, -0.120, 0.140),
  (9, "needle", "silver", "cylinder", 0.430, -0.260, 0.060),
  (10, "skein", "blue", "sphere", 0.580, 0.220, 0.100),
  (11, "skein", "red", "sphere", 0.580, 0.090, 0.100),
  (12, "skein", "green", "sphere", 0.580, -0.040, 0.100),
  (13, "buckle", "silver", "box", 0.580, -0.170, 0.050),
  (14, "swatch", "red", "box", 0.580, -0.300, 0.120),
  (15, "basket", "brown", "box", 0.320, 0.540, 0.260),
  (16, "basket", "brown", "box", 0.740, 0.540, 0.260),
  (17, "bowl", "blue", "cylinder", 0.330, -0.530, 0.200),
  (18, "box", "white", "box", 0.760, -0.450, 0.240),
  (19, "spool", "red", "cylinder", 0.310, -0.510, 0.050),
  (20, "buckle", "silver", "box", 0.350, -0.560, 0.050),
 ]),
 "zh_shiyantai": ("blind set 31: 化学实验台 (Chinese values). Front row 5 试剂瓶 棕/白/棕/棕/白; row 2 "
   "锥形瓶 大白 6 / 小白 7 / 小蓝 8, 银药匙 9; row 3 培养皿 白/白/黄, 红温度计. TWO BLUE 托盘 on the left at "
   "the same y, front (14) and back (15); 黄桶 front right (16) holding a 棕试剂瓶 18 and a 白培养皿 19; "
   "白盒子 back right (17).", [
  (1, "试剂瓶", "棕色", "圆柱体", 0.300, 0.250, 0.080),
  (2, "试剂瓶", "白色", "圆柱体", 0.300, 0.125, 0.080),
  (3, "试剂瓶", "棕色", "圆柱体", 0.300, 0.000, 0.080),
  (4, "试剂瓶", "棕色", "圆柱体", 0.300, -0.125, 0.080),
  (5, "试剂瓶", "白色", "圆柱体", 0.300, -0.250, 0.080),
  (6, "锥形瓶", "白色", "圆锥体", 0.450, 0.220, 0.160),
  (7, "锥形瓶", "白色", "圆锥体", 0.450, 0.070, 0.100),
  (8, "锥形瓶", "蓝色", "圆锥体", 0.450, -0.080, 0.100),
  (9, "药匙", "银色", "长方体", 0.450, -0.230, 0.120),
  (10, "培养皿", "白色", "圆柱体", 0.600, 0.200, 0.090),
  (11, "培养皿", "白色", "圆柱体", 0.600, 0.070, 0.090),
  (12, "培养皿", "黄色", "圆柱体", 0.600, -0.060, 0.090),
  (13, "温度计", "红色", "圆柱体", 0.600, -0.220, 0.200),
  (14, "托盘", "蓝色", "长方体", 0.350, 0.550, 0.260),
  (15, "托盘", "蓝色", "长方体", 0.750, 0.550, 0.260),
  (16, "桶", "黄色", "圆柱体", 0.340, -0.550, 0.240),
  (17, "盒子", "白色", "长方体", 0.760, -0.460, 0.260),
  (18, "试剂瓶", "棕色", "圆柱体", 0.320, -0.530, 0.080),
  (19, "培养皿", "白色", "圆柱体", 0.370, -0.570, 0.090),
 ]),
 "zh_shaobing": ("blind set 31: 烧饼铺柜台 (Chinese values). Front row 5 花卷 白/黄/白/白/黄; row 2 烧饼 "
   "大黄 6 / 小黄 7 / 小棕 8, 棕擀面杖 9; row 3 窝头 黄 10, 11, 棕锅盔, 红枣糕. TWO BROWN 篮子 in front, "
   "left (14, holding a 白花卷 18 and a 黄窝头 19) and right (15, empty); 白托盘 back left (16); 红盒子 "
   "back right (17).", [
  (1, "花卷", "白色", "圆柱体", 0.290, 0.240, 0.080),
  (2, "花卷", "黄色", "圆柱体", 0.290, 0.120, 0.080),
  (3, "花卷", "白色", "圆柱体", 0.290, 0.000, 0.080),
  (4, "花卷", "白色", "圆柱体", 0.290, -0.120, 0.080),
  (5, "花卷", "黄色", "圆柱体", 0.290, -0.240, 0.080),
  (6, "烧饼", "黄色", "圆柱体", 0.440, 0.210, 0.160),
  (7, "烧饼", "黄色", "圆柱体", 0.440, 0.050, 0.110),
  (8, "烧饼", "棕色", "圆柱体", 0.440, -0.100, 0.110),
  (9, "擀面杖", "棕色", "圆柱体", 0.440, -0.270, 0.300),
  (10, "窝头", "黄色", "圆锥体", 0.600, 0.180, 0.070),
  (11, "窝头", "黄色", "圆锥体", 0.600, 0.060, 0.070),
  (12, "锅盔", "棕色", "圆柱体", 0.600, -0.100, 0.180),
  (13, "枣糕", "红色", "长方体", 0.600, -0.260, 0.120),
  (14, "篮子", "棕色", "长方体", 0.330, 0.540, 0.260),
  (15, "篮子", "棕色", "长方体", 0.330, -0.540, 0.260),
  (16, "托盘", "白色", "长方体", 0.760, 0.440, 0.280),
  (17, "盒子", "红色", "长方体", 0.770, -0.430, 0.240),
  (18, "花卷", "白色", "圆柱体", 0.310, 0.520, 0.080),
  (19, "窝头", "黄色", "圆锥体", 0.360, 0.570, 0.070),
 ]),
}


def z_of(name, size):
    return 0.650 if name in CONTAINERS else 0.625 + size / 2


def main():
    os.makedirs(OUT, exist_ok=True)
    for scene, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', "<!-- %s -->" % comment,
                 '<semantic_map frame="robot">']
        for i, name, color, shape, x, y, size in objs:
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" '
                         'z="%.4f" size="%.3f"/>' % (i, name, color, shape, x, y, z_of(name, size), size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, scene + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        print("wrote", scene, len(objs))


if __name__ == "__main__":
    main()
