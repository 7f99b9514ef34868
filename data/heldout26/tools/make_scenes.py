"""Writes the five blind-set-26 maps (contracts section 1).

Loose objects sit on the table top: z = 0.625 + size/2. Containers: z = 0.650.
Each row: (id, name, color, shape, x, y, size, is_container).
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")

C = True  # container marker

SCENES = {
    "bike_bench": ("en",
        "blind set 26: bicycle workshop bench, crowded (17 loose). Front row 5 valves "
        "silver/black/silver/silver/red; row 2 pedals big black 6 / small black 7 / small "
        "silver 8, bells yellow 9 / silver 10; row 3 sprockets big 11 / small 12 (silver), "
        "black chain 13, grips red 14 / black 15; back row black pump 16, brown saddle 17. "
        "THREE GREY BINS: front left 18, front right 19, back left 20; black box back right "
        "21 holding a silver valve 22 and a black grip 23.",
        [
            (1, "valve", "silver", "cylinder", 0.285, 0.250, 0.040, False),
            (2, "valve", "black", "cylinder", 0.285, 0.130, 0.040, False),
            (3, "valve", "silver", "cylinder", 0.285, 0.010, 0.040, False),
            (4, "valve", "silver", "cylinder", 0.285, -0.110, 0.040, False),
            (5, "valve", "red", "cylinder", 0.285, -0.230, 0.040, False),
            (6, "pedal", "black", "box", 0.430, 0.240, 0.110, False),
            (7, "pedal", "black", "box", 0.430, 0.100, 0.070, False),
            (8, "pedal", "silver", "box", 0.430, -0.040, 0.070, False),
            (9, "bell", "yellow", "cylinder", 0.430, -0.180, 0.065, False),
            (10, "bell", "silver", "cylinder", 0.430, -0.310, 0.065, False),
            (11, "sprocket", "silver", "cylinder", 0.575, 0.230, 0.130, False),
            (12, "sprocket", "silver", "cylinder", 0.575, 0.090, 0.085, False),
            (13, "chain", "black", "box", 0.575, -0.050, 0.180, False),
            (14, "grip", "red", "cylinder", 0.575, -0.190, 0.110, False),
            (15, "grip", "black", "cylinder", 0.575, -0.320, 0.110, False),
            (16, "pump", "black", "cylinder", 0.705, 0.120, 0.260, False),
            (17, "saddle", "brown", "box", 0.705, -0.100, 0.240, False),
            (18, "bin", "grey", "cylinder", 0.360, 0.560, 0.240, C),
            (19, "bin", "grey", "cylinder", 0.360, -0.575, 0.240, C),
            (20, "bin", "grey", "cylinder", 0.790, 0.430, 0.240, C),
            (21, "box", "black", "box", 0.790, -0.400, 0.260, C),
            (22, "valve", "silver", "cylinder", 0.770, -0.380, 0.040, False),
            (23, "grip", "black", "cylinder", 0.820, -0.430, 0.110, False),
        ]),
    "aquarium_shelf": ("en",
        "blind set 26: aquarium-supplies shelf. Front row pebbles white/grey/white/white + "
        "pink shell 5; row 2 heaters big black 6 / small black 7, green siphon 8, grey "
        "airstone 9; row 3 corals big orange 10 / small orange 11 / small pink 12, grey "
        "castle 13; back row shells white 14 / orange 15, blue airstone 16. TWO BLUE BUCKETS "
        "on the right, front 17 and back 18; white tray front left 19 holding a pink shell 21 "
        "and a white pebble 22; green box back left 20 (empty).",
        [
            (1, "pebble", "white", "sphere", 0.290, 0.230, 0.035, False),
            (2, "pebble", "grey", "sphere", 0.290, 0.110, 0.035, False),
            (3, "pebble", "white", "sphere", 0.290, -0.010, 0.035, False),
            (4, "pebble", "white", "sphere", 0.290, -0.130, 0.035, False),
            (5, "shell", "pink", "sphere", 0.290, -0.250, 0.060, False),
            (6, "heater", "black", "cylinder", 0.440, 0.250, 0.220, False),
            (7, "heater", "black", "cylinder", 0.440, 0.080, 0.140, False),
            (8, "siphon", "green", "cylinder", 0.440, -0.090, 0.200, False),
            (9, "airstone", "grey", "cylinder", 0.440, -0.230, 0.045, False),
            (10, "coral", "orange", "sphere", 0.590, 0.200, 0.150, False),
            (11, "coral", "orange", "sphere", 0.590, 0.060, 0.090, False),
            (12, "coral", "pink", "sphere", 0.590, -0.080, 0.090, False),
            (13, "castle", "grey", "box", 0.590, -0.230, 0.160, False),
            (14, "shell", "white", "sphere", 0.700, 0.160, 0.060, False),
            (15, "shell", "orange", "sphere", 0.700, 0.020, 0.060, False),
            (16, "airstone", "blue", "cylinder", 0.700, -0.120, 0.045, False),
            (17, "bucket", "blue", "cylinder", 0.340, -0.565, 0.250, C),
            (18, "bucket", "blue", "cylinder", 0.780, -0.480, 0.250, C),
            (19, "tray", "white", "box", 0.345, 0.575, 0.280, C),
            (20, "box", "green", "box", 0.790, 0.440, 0.240, C),
            (21, "shell", "pink", "sphere", 0.325, 0.550, 0.060, False),
            (22, "pebble", "white", "sphere", 0.375, 0.600, 0.035, False),
        ]),
    "game_table": ("en",
        "blind set 26: board-game table. Front row 6 pawns white/black/white/white/black/white "
        "(even: no middle pawn); row 2 meeples red/blue/red/yellow/red; row 3 rooks big black "
        "12 / small black 13 / small white 14, an orange (fruit) 15; back row tokens orange 16 "
        "/ orange 17 / green 18. TWO BROWN BOXES front left 19 (holding a white pawn 23 and an "
        "orange token 24) and front right 20 (empty); white bowl back left 21; black tray back "
        "right 22.",
        [
            (1, "pawn", "white", "cylinder", 0.300, 0.275, 0.045, False),
            (2, "pawn", "black", "cylinder", 0.300, 0.165, 0.045, False),
            (3, "pawn", "white", "cylinder", 0.300, 0.055, 0.045, False),
            (4, "pawn", "white", "cylinder", 0.300, -0.055, 0.045, False),
            (5, "pawn", "black", "cylinder", 0.300, -0.165, 0.045, False),
            (6, "pawn", "white", "cylinder", 0.300, -0.275, 0.045, False),
            (7, "meeple", "red", "box", 0.445, 0.240, 0.040, False),
            (8, "meeple", "blue", "box", 0.445, 0.120, 0.040, False),
            (9, "meeple", "red", "box", 0.445, 0.000, 0.040, False),
            (10, "meeple", "yellow", "box", 0.445, -0.120, 0.040, False),
            (11, "meeple", "red", "box", 0.445, -0.240, 0.040, False),
            (12, "rook", "black", "cylinder", 0.590, 0.220, 0.090, False),
            (13, "rook", "black", "cylinder", 0.590, 0.090, 0.060, False),
            (14, "rook", "white", "cylinder", 0.590, -0.040, 0.060, False),
            (15, "orange", "orange", "sphere", 0.590, -0.190, 0.075, False),
            (16, "token", "orange", "cylinder", 0.720, 0.120, 0.030, False),
            (17, "token", "orange", "cylinder", 0.720, 0.000, 0.030, False),
            (18, "token", "green", "cylinder", 0.720, -0.120, 0.030, False),
            (19, "box", "brown", "box", 0.330, 0.565, 0.240, C),
            (20, "box", "brown", "box", 0.330, -0.570, 0.240, C),
            (21, "bowl", "white", "cylinder", 0.790, 0.400, 0.180, C),
            (22, "tray", "black", "box", 0.790, -0.420, 0.280, C),
            (23, "pawn", "white", "cylinder", 0.310, 0.540, 0.045, False),
            (24, "token", "orange", "cylinder", 0.350, 0.600, 0.030, False),
        ]),
    "zh_chaxi": ("zh",
        "blind set 26: 茶席 (Chinese values). Front row 5 品茗杯 白/白/绿/白/绿; row 2 公道杯 "
        "大白 6 / 小白 7 / 小绿 8, 棕茶宠 9; row 3 闻香杯 白 10 / 白 11, 棕茶夹 12, 黄茶则 13; "
        "back row 杯垫 红 14 / 棕 15 / 红 16. TWO BLACK 托盘: left front 17, right back 18; 白碗 "
        "right front 19 holding a 绿品茗杯 21 and a 棕茶宠 22; 黄盒子 left back 20 (empty).",
        [
            (1, "品茗杯", "白色", "圆柱体", 0.295, 0.240, 0.050, False),
            (2, "品茗杯", "白色", "圆柱体", 0.295, 0.120, 0.050, False),
            (3, "品茗杯", "绿色", "圆柱体", 0.295, 0.000, 0.050, False),
            (4, "品茗杯", "白色", "圆柱体", 0.295, -0.120, 0.050, False),
            (5, "品茗杯", "绿色", "圆柱体", 0.295, -0.240, 0.050, False),
            (6, "公道杯", "白色", "圆柱体", 0.440, 0.230, 0.120, False),
            (7, "公道杯", "白色", "圆柱体", 0.440, 0.080, 0.080, False),
            (8, "公道杯", "绿色", "圆柱体", 0.440, -0.070, 0.080, False),
            (9, "茶宠", "棕色", "球体", 0.440, -0.220, 0.070, False),
            (10, "闻香杯", "白色", "圆柱体", 0.585, 0.190, 0.055, False),
            (11, "闻香杯", "白色", "圆柱体", 0.585, 0.060, 0.055, False),
            (12, "茶夹", "棕色", "长方体", 0.585, -0.080, 0.180, False),
            (13, "茶则", "黄色", "长方体", 0.585, -0.230, 0.140, False),
            (14, "杯垫", "红色", "圆柱体", 0.715, 0.140, 0.090, False),
            (15, "杯垫", "棕色", "圆柱体", 0.715, 0.010, 0.090, False),
            (16, "杯垫", "红色", "圆柱体", 0.715, -0.120, 0.090, False),
            (17, "托盘", "黑色", "长方体", 0.345, 0.565, 0.280, C),
            (18, "托盘", "黑色", "长方体", 0.775, -0.455, 0.280, C),
            (19, "碗", "白色", "圆柱体", 0.340, -0.560, 0.200, C),
            (20, "盒子", "黄色", "长方体", 0.785, 0.430, 0.240, C),
            (21, "品茗杯", "绿色", "圆柱体", 0.320, -0.540, 0.050, False),
            (22, "茶宠", "棕色", "球体", 0.370, -0.590, 0.070, False),
        ]),
    "zh_qiju": ("zh",
        "blind set 26: 棋具桌 (Chinese values). Front row 5 跳棋 红/红/蓝/红/绿; row 2 麻将 "
        "白/绿/白/白 + 橙子 10; row 3 卡片 大蓝 11 / 小蓝 12 / 小橙 13, 黑棋钟 14; back row 绿麻将 "
        "15, 黄跳棋 16. TWO RED 盒子 on the left: front 17 (holding a 红跳棋 21 and a 白麻将 22) "
        "and back 18 (empty); 白碗 right front 19; 棕篮子 right back 20 holding a 橙子 23.",
        [
            (1, "跳棋", "红色", "球体", 0.305, 0.250, 0.030, False),
            (2, "跳棋", "红色", "球体", 0.305, 0.130, 0.030, False),
            (3, "跳棋", "蓝色", "球体", 0.305, 0.010, 0.030, False),
            (4, "跳棋", "红色", "球体", 0.305, -0.110, 0.030, False),
            (5, "跳棋", "绿色", "球体", 0.305, -0.230, 0.030, False),
            (6, "麻将", "白色", "长方体", 0.450, 0.240, 0.040, False),
            (7, "麻将", "绿色", "长方体", 0.450, 0.110, 0.040, False),
            (8, "麻将", "白色", "长方体", 0.450, -0.020, 0.040, False),
            (9, "麻将", "白色", "长方体", 0.450, -0.150, 0.040, False),
            (10, "橙子", "橙色", "球体", 0.450, -0.290, 0.080, False),
            (11, "卡片", "蓝色", "长方体", 0.600, 0.200, 0.120, False),
            (12, "卡片", "蓝色", "长方体", 0.600, 0.060, 0.080, False),
            (13, "卡片", "橙色", "长方体", 0.600, -0.080, 0.080, False),
            (14, "棋钟", "黑色", "长方体", 0.600, -0.240, 0.160, False),
            (15, "麻将", "绿色", "长方体", 0.735, 0.080, 0.040, False),
            (16, "跳棋", "黄色", "球体", 0.735, -0.060, 0.030, False),
            (17, "盒子", "红色", "长方体", 0.340, 0.565, 0.240, C),
            (18, "盒子", "红色", "长方体", 0.790, 0.440, 0.240, C),
            (19, "碗", "白色", "圆柱体", 0.350, -0.560, 0.200, C),
            (20, "篮子", "棕色", "长方体", 0.785, -0.440, 0.280, C),
            (21, "跳棋", "红色", "球体", 0.320, 0.545, 0.030, False),
            (22, "麻将", "白色", "长方体", 0.370, 0.590, 0.040, False),
            (23, "橙子", "橙色", "球体", 0.795, -0.430, 0.080, False),
        ]),
}


def z_of(size, container):
    return 0.650 if container else 0.625 + size / 2


def write(name, lang, comment, rows):
    lines = ['<?xml version="1.0" encoding="utf-8"?>',
             "<!-- %s -->" % comment,
             '<semantic_map frame="robot">']
    for (i, n, c, sh, x, y, s, cont) in rows:
        lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" '
                     'z="%.4f" size="%.3f"/>' % (i, n, c, sh, x, y, z_of(s, cont), s))
    lines.append("</semantic_map>")
    with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    for name, (lang, comment, rows) in SCENES.items():
        write(name, lang, comment, rows)
        print("wrote", name, len(rows), "objects")
