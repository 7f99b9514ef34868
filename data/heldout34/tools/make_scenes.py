"""Writes the five maps of blind set 34 (objects at z = 0.625 + size/2, containers at 0.650)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"bin", "basket", "box", "tray", "bowl", "bucket", "篮子", "盒子", "托盘", "桶", "碗"}

# (id, name, colour, shape, x, y, size)
SCENES = {
 "sorting_bench": ("hardware shop sorting bench, crowded (16 loose). Front row 5 grommets black/silver/black/black/silver; "
  "row 2 brackets big silver 6 / small silver 7 / small black 8, black latch 9; row 3 brown dowels 10, 11, casters big black 12 / "
  "small black 13, silver latch 14; row 4 spacers white 15 / red 16. TWO BLUE BINS at the back, left (17, holding a black grommet 21 "
  "and a white spacer 22) and right (18); red tray front right (19) holding a small silver bracket 23; yellow box front left (20).", "en", [
  (1, "grommet", "black", "cylinder", 0.290, 0.250, 0.040),
  (2, "grommet", "silver", "cylinder", 0.290, 0.125, 0.040),
  (3, "grommet", "black", "cylinder", 0.290, 0.000, 0.040),
  (4, "grommet", "black", "cylinder", 0.290, -0.125, 0.040),
  (5, "grommet", "silver", "cylinder", 0.290, -0.250, 0.040),
  (6, "bracket", "silver", "box", 0.430, 0.230, 0.150),
  (7, "bracket", "silver", "box", 0.430, 0.080, 0.090),
  (8, "bracket", "black", "box", 0.430, -0.070, 0.090),
  (9, "latch", "black", "box", 0.430, -0.220, 0.070),
  (10, "dowel", "brown", "cylinder", 0.570, 0.240, 0.120),
  (11, "dowel", "brown", "cylinder", 0.570, 0.100, 0.120),
  (12, "caster", "black", "cylinder", 0.570, -0.040, 0.100),
  (13, "caster", "black", "cylinder", 0.570, -0.170, 0.060),
  (14, "latch", "silver", "box", 0.570, -0.300, 0.070),
  (15, "spacer", "white", "cylinder", 0.710, 0.090, 0.030),
  (16, "spacer", "red", "cylinder", 0.710, -0.060, 0.030),
  (17, "bin", "blue", "cylinder", 0.760, 0.440, 0.260),
  (18, "bin", "blue", "cylinder", 0.760, -0.440, 0.260),
  (19, "tray", "red", "box", 0.340, -0.560, 0.280),
  (20, "box", "yellow", "box", 0.340, 0.560, 0.240),
  (21, "grommet", "black", "cylinder", 0.740, 0.410, 0.040),
  (22, "spacer", "white", "cylinder", 0.790, 0.480, 0.030),
  (23, "bracket", "silver", "box", 0.330, -0.540, 0.090),
 ]),
 "picnic_table": ("picnic table. Front row 4 tumblers red/orange/red/red (even row; middle red = 3); row 2 watermelons big green 5 / "
  "small green 6, an orange (fruit) 7, yellow cracker 8; row 3 green pickles 9, 10, brown drumstick 11, silver skewer 12. "
  "TWO BROWN BASKETS on the right at the same y, front (13) and back (14, holding an orange 17); blue bowl back left (15) holding a "
  "pickle 18; white tray front left (16) holding a red tumbler 19.", "en", [
  (1, "tumbler", "red", "cylinder", 0.300, 0.210, 0.090),
  (2, "tumbler", "orange", "cylinder", 0.300, 0.070, 0.090),
  (3, "tumbler", "red", "cylinder", 0.300, -0.070, 0.090),
  (4, "tumbler", "red", "cylinder", 0.300, -0.210, 0.090),
  (5, "watermelon", "green", "sphere", 0.460, 0.230, 0.200),
  (6, "watermelon", "green", "sphere", 0.460, 0.020, 0.130),
  (7, "orange", "orange", "sphere", 0.460, -0.150, 0.080),
  (8, "cracker", "yellow", "box", 0.460, -0.280, 0.060),
  (9, "pickle", "green", "cylinder", 0.620, 0.200, 0.070),
  (10, "pickle", "green", "cylinder", 0.620, 0.070, 0.070),
  (11, "drumstick", "brown", "irregular", 0.620, -0.070, 0.120),
  (12, "skewer", "silver", "cylinder", 0.620, -0.220, 0.180),
  (13, "basket", "brown", "box", 0.340, -0.470, 0.280),
  (14, "basket", "brown", "box", 0.780, -0.470, 0.280),
  (15, "bowl", "blue", "cylinder", 0.780, 0.420, 0.200),
  (16, "tray", "white", "box", 0.340, 0.500, 0.260),
  (17, "orange", "orange", "sphere", 0.760, -0.450, 0.080),
  (18, "pickle", "green", "cylinder", 0.770, 0.400, 0.070),
  (19, "tumbler", "red", "cylinder", 0.350, 0.490, 0.090),
 ]),
 "changing_table": ("baby-changing table. Front row 4 booties pink/blue/pink/pink + white mitten 5; row 2 diapers big white 6 / "
  "small white 7, onesies pink 8 / white 9; row 3 beanies yellow 10 / pink 11, white swaddle 12, small white diaper 13. "
  "TWO PINK BASKETS in front at the same x, left (14) and right (15, holding a pink bootie 18); white bin at the back (16) holding "
  "a small white diaper 19; blue tray back left (17).", "en", [
  (1, "bootie", "pink", "box", 0.300, 0.260, 0.070),
  (2, "bootie", "blue", "box", 0.300, 0.130, 0.070),
  (3, "bootie", "pink", "box", 0.300, 0.010, 0.070),
  (4, "bootie", "pink", "box", 0.300, -0.110, 0.070),
  (5, "mitten", "white", "box", 0.300, -0.240, 0.060),
  (6, "diaper", "white", "box", 0.450, 0.230, 0.160),
  (7, "diaper", "white", "box", 0.450, 0.070, 0.110),
  (8, "onesie", "pink", "box", 0.450, -0.080, 0.140),
  (9, "onesie", "white", "box", 0.450, -0.230, 0.140),
  (10, "beanie", "yellow", "sphere", 0.620, 0.200, 0.090),
  (11, "beanie", "pink", "sphere", 0.620, 0.060, 0.090),
  (12, "swaddle", "white", "box", 0.620, -0.110, 0.180),
  (13, "diaper", "white", "box", 0.620, -0.290, 0.110),
  (14, "basket", "pink", "box", 0.330, 0.550, 0.260),
  (15, "basket", "pink", "box", 0.330, -0.550, 0.260),
  (16, "bin", "white", "cylinder", 0.800, 0.000, 0.220),
  (17, "tray", "blue", "box", 0.780, 0.420, 0.260),
  (18, "bootie", "pink", "box", 0.320, -0.530, 0.070),
  (19, "diaper", "white", "box", 0.790, 0.020, 0.110),
 ]),
 "zh_fenjiantai": ("五金店分拣台 (Chinese values). Front row 5 膨胀管 黄/红/黄/黄/红; row 2 角码 大银 6 / 小银 7 / 小黑 8, 白门吸 9; "
  "row 3 扎带 黑 10 / 白 11, 插销 银 12 / 黑 13; row 4 银拉手 14. TWO BLUE 托盘 on the left at the same y, front (15) and back "
  "(16, holding a 黑扎带 21); 红桶 front right (17) holding a 小银角码 19; 黄盒子 back right (18) holding a 黄膨胀管 20.", "zh", [
  (1, "膨胀管", "黄色", "圆柱体", 0.290, 0.230, 0.040),
  (2, "膨胀管", "红色", "圆柱体", 0.290, 0.110, 0.040),
  (3, "膨胀管", "黄色", "圆柱体", 0.290, -0.010, 0.040),
  (4, "膨胀管", "黄色", "圆柱体", 0.290, -0.130, 0.040),
  (5, "膨胀管", "红色", "圆柱体", 0.290, -0.250, 0.040),
  (6, "角码", "银色", "长方体", 0.440, 0.210, 0.130),
  (7, "角码", "银色", "长方体", 0.440, 0.060, 0.080),
  (8, "角码", "黑色", "长方体", 0.440, -0.090, 0.080),
  (9, "门吸", "白色", "圆柱体", 0.440, -0.240, 0.070),
  (10, "扎带", "黑色", "不规则", 0.590, 0.210, 0.100),
  (11, "扎带", "白色", "不规则", 0.590, 0.070, 0.100),
  (12, "插销", "银色", "长方体", 0.590, -0.070, 0.090),
  (13, "插销", "黑色", "长方体", 0.590, -0.210, 0.090),
  (14, "拉手", "银色", "长方体", 0.720, 0.060, 0.140),
  (15, "托盘", "蓝色", "长方体", 0.320, 0.530, 0.260),
  (16, "托盘", "蓝色", "长方体", 0.770, 0.530, 0.260),
  (17, "桶", "红色", "圆柱体", 0.340, -0.540, 0.240),
  (18, "盒子", "黄色", "长方体", 0.770, -0.420, 0.240),
  (19, "角码", "银色", "长方体", 0.330, -0.520, 0.080),
  (20, "膨胀管", "黄色", "圆柱体", 0.760, -0.400, 0.040),
  (21, "扎带", "黑色", "不规则", 0.790, 0.510, 0.100),
 ]),
 "zh_caitan": ("菜摊 (Chinese values). Front row 5 鸭梨 黄/黄/绿/黄/黄; row 2 萝卜 大绿 6 / 小绿 7 / 小白 8, 橙子 9; row 3 胡萝卜 "
  "10, 11, 绿豆角 12, 绿苦瓜 13. THREE BROWN 篮子 at the back, left (14, holding a 绿鸭梨 20), middle (15, holding a 胡萝卜 19) "
  "and right (16); 红盒子 front left (17) holding a 橙子 21; 白桶 front right (18).", "zh", [
  (1, "鸭梨", "黄色", "球体", 0.290, 0.240, 0.080),
  (2, "鸭梨", "黄色", "球体", 0.290, 0.120, 0.080),
  (3, "鸭梨", "绿色", "球体", 0.290, 0.000, 0.080),
  (4, "鸭梨", "黄色", "球体", 0.290, -0.120, 0.080),
  (5, "鸭梨", "黄色", "球体", 0.290, -0.240, 0.080),
  (6, "萝卜", "绿色", "圆柱体", 0.440, 0.220, 0.180),
  (7, "萝卜", "绿色", "圆柱体", 0.440, 0.050, 0.120),
  (8, "萝卜", "白色", "圆柱体", 0.440, -0.100, 0.120),
  (9, "橙子", "橙色", "球体", 0.440, -0.250, 0.080),
  (10, "胡萝卜", "橙色", "圆柱体", 0.610, 0.200, 0.150),
  (11, "胡萝卜", "橙色", "圆柱体", 0.610, 0.040, 0.150),
  (12, "豆角", "绿色", "不规则", 0.610, -0.110, 0.180),
  (13, "苦瓜", "绿色", "圆柱体", 0.610, -0.290, 0.160),
  (14, "篮子", "棕色", "长方体", 0.800, 0.420, 0.220),
  (15, "篮子", "棕色", "长方体", 0.800, 0.000, 0.220),
  (16, "篮子", "棕色", "长方体", 0.800, -0.420, 0.220),
  (17, "盒子", "红色", "长方体", 0.340, 0.550, 0.240),
  (18, "桶", "白色", "圆柱体", 0.335, -0.565, 0.240),
  (19, "胡萝卜", "橙色", "圆柱体", 0.790, 0.015, 0.150),
  (20, "鸭梨", "绿色", "球体", 0.800, 0.400, 0.080),
  (21, "橙子", "橙色", "球体", 0.330, 0.530, 0.080),
 ]),
}


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, _vals, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- blind set 34: %s -->" % comment, '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, size) in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + size / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z, size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write()
    print("wrote", ", ".join(sorted(SCENES)))
