"""Writes the five blind-set-30 maps (contracts §1). Throwaway helper.

Loose objects at z = 0.625 + size/2, containers at z = 0.650.
Rows: (id, name, color, shape, x, y, size, is_container)
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")

C = True  # container

SCENES = {
    "rework_bench": ("en",
        "blind set 30: electronics rework bench, crowded (16 loose). Front row of 6 blade fuses "
        "red/blue/red/yellow/red/blue; row 2 capacitors big blue 7 / small blue 8 / small black 9 / "
        "big black 10 + big silver solder spool 11; row 3 green inductor, black heatsink, white "
        "connectors 14, 15, small silver spool 16. TWO GREY BINS: left, mid-depth (17, holding a white "
        "connector 23) and front right (18); black tray back right (19) holding a small blue capacitor "
        "21 and a red fuse 22; blue box back left (20).",
        [
            (1, "fuse", "red", "box", 0.290, 0.300, 0.030),
            (2, "fuse", "blue", "box", 0.290, 0.180, 0.030),
            (3, "fuse", "red", "box", 0.290, 0.060, 0.030),
            (4, "fuse", "yellow", "box", 0.290, -0.060, 0.030),
            (5, "fuse", "red", "box", 0.290, -0.180, 0.030),
            (6, "fuse", "blue", "box", 0.290, -0.300, 0.030),
            (7, "capacitor", "blue", "cylinder", 0.430, 0.280, 0.090),
            (8, "capacitor", "blue", "cylinder", 0.430, 0.140, 0.050),
            (9, "capacitor", "black", "cylinder", 0.430, 0.000, 0.050),
            (10, "capacitor", "black", "cylinder", 0.430, -0.140, 0.090),
            (11, "spool", "silver", "cylinder", 0.430, -0.290, 0.110),
            (12, "inductor", "green", "cylinder", 0.580, 0.250, 0.040),
            (13, "heatsink", "black", "box", 0.580, 0.110, 0.080),
            (14, "connector", "white", "box", 0.580, -0.030, 0.050),
            (15, "connector", "white", "box", 0.580, -0.160, 0.050),
            (16, "spool", "silver", "cylinder", 0.580, -0.300, 0.070),
            (17, "bin", "grey", "box", 0.550, 0.500, 0.240, C),
            (18, "bin", "grey", "box", 0.320, -0.500, 0.240, C),
            (19, "tray", "black", "box", 0.790, -0.380, 0.300, C),
            (20, "box", "blue", "box", 0.800, 0.300, 0.220, C),
            (21, "capacitor", "blue", "cylinder", 0.770, -0.350, 0.050),
            (22, "fuse", "red", "box", 0.820, -0.420, 0.030),
            (23, "connector", "white", "box", 0.540, 0.520, 0.050),
        ]),
    "tackle_table": ("en",
        "blind set 30: fishing-tackle table. Front row 5 floats red/yellow/red/red/yellow; row 2 reels "
        "big black 6 / small black 7 / small silver 8 + grey sinker 9; row 3 lures green/pink/green + "
        "yellow jig 13. TWO GREEN BOXES at the back, same x, left (14, holding a pink lure 18 and a red "
        "float 19) and right (15); white bucket front right (16, holding a grey sinker 20); orange tray "
        "front left (17).",
        [
            (1, "float", "red", "sphere", 0.300, 0.240, 0.040),
            (2, "float", "yellow", "sphere", 0.300, 0.120, 0.040),
            (3, "float", "red", "sphere", 0.300, 0.000, 0.040),
            (4, "float", "red", "sphere", 0.300, -0.120, 0.040),
            (5, "float", "yellow", "sphere", 0.300, -0.240, 0.040),
            (6, "reel", "black", "cylinder", 0.450, 0.250, 0.120),
            (7, "reel", "black", "cylinder", 0.450, 0.100, 0.080),
            (8, "reel", "silver", "cylinder", 0.450, -0.050, 0.080),
            (9, "sinker", "grey", "sphere", 0.450, -0.200, 0.030),
            (10, "lure", "green", "box", 0.600, 0.220, 0.070),
            (11, "lure", "pink", "box", 0.600, 0.080, 0.070),
            (12, "lure", "green", "box", 0.600, -0.060, 0.070),
            (13, "jig", "yellow", "box", 0.600, -0.220, 0.050),
            (14, "box", "green", "box", 0.790, 0.360, 0.240, C),
            (15, "box", "green", "box", 0.790, -0.100, 0.240, C),
            (16, "bucket", "white", "cylinder", 0.470, -0.500, 0.260, C),
            (17, "tray", "orange", "box", 0.310, 0.480, 0.260, C),
            (18, "lure", "pink", "box", 0.780, 0.340, 0.070),
            (19, "float", "red", "sphere", 0.810, 0.390, 0.040),
            (20, "sinker", "grey", "sphere", 0.460, -0.490, 0.030),
        ]),
    "camp_tarp": ("en",
        "blind set 30: camping gear on a tarp. A COLUMN of 4 tent pegs along the left edge (same y), "
        "front to back silver 1 / orange 2 / silver 3 / silver 4; front row cups silver/blue/silver; "
        "torches big black 8 / small black 9 / small yellow 10 + orange spork 11; stuff sacks red/green/"
        "red. TWO BLUE BUCKETS on the right, same y, front (15) and back (16, holding a green sack 20); "
        "brown basket at the back (17, holding a silver cup 18 and an orange peg 19).",
        [
            (1, "peg", "silver", "cylinder", 0.300, 0.440, 0.160),
            (2, "peg", "orange", "cylinder", 0.420, 0.440, 0.160),
            (3, "peg", "silver", "cylinder", 0.540, 0.440, 0.160),
            (4, "peg", "silver", "cylinder", 0.660, 0.440, 0.160),
            (5, "cup", "silver", "cylinder", 0.300, 0.210, 0.090),
            (6, "cup", "blue", "cylinder", 0.300, 0.060, 0.090),
            (7, "cup", "silver", "cylinder", 0.300, -0.080, 0.090),
            (8, "torch", "black", "cylinder", 0.460, 0.200, 0.200),
            (9, "torch", "black", "cylinder", 0.460, 0.040, 0.120),
            (10, "torch", "yellow", "cylinder", 0.460, -0.110, 0.120),
            (11, "spork", "orange", "box", 0.460, -0.260, 0.160),
            (12, "sack", "red", "box", 0.620, 0.220, 0.160),
            (13, "sack", "green", "box", 0.620, 0.060, 0.160),
            (14, "sack", "red", "box", 0.620, -0.100, 0.160),
            (15, "bucket", "blue", "cylinder", 0.340, -0.420, 0.240, C),
            (16, "bucket", "blue", "cylinder", 0.700, -0.420, 0.240, C),
            (17, "basket", "brown", "box", 0.800, 0.150, 0.260, C),
            (18, "cup", "silver", "cylinder", 0.790, 0.120, 0.090),
            (19, "peg", "orange", "cylinder", 0.820, 0.190, 0.160),
            (20, "sack", "green", "box", 0.700, -0.400, 0.160),
        ]),
    "zh_huazhuang": ("zh",
        "blind set 30: 化妆品柜台 (Chinese values), crowded. Front row 6 口红 红/粉/红/紫/红/粉 (even); "
        "row 2 指甲油 红/黑/红/粉 + 棕眉笔 11; row 3 粉饼 大黑 12 / 小黑 13 / 小粉 14 + 白香水 15. TWO BLACK "
        "托盘 at the same x, left (16) and right (17); 白盒子 back centre (18, holding a 红口红 20 and a 粉指甲油 "
        "21); 粉篮子 back left (19, holding a small black 粉饼 22).",
        [
            (1, "口红", "红色", "圆柱体", 0.300, 0.250, 0.075),
            (2, "口红", "粉色", "圆柱体", 0.300, 0.150, 0.075),
            (3, "口红", "红色", "圆柱体", 0.300, 0.050, 0.075),
            (4, "口红", "紫色", "圆柱体", 0.300, -0.050, 0.075),
            (5, "口红", "红色", "圆柱体", 0.300, -0.150, 0.075),
            (6, "口红", "粉色", "圆柱体", 0.300, -0.250, 0.075),
            (7, "指甲油", "红色", "圆柱体", 0.440, 0.240, 0.060),
            (8, "指甲油", "黑色", "圆柱体", 0.440, 0.100, 0.060),
            (9, "指甲油", "红色", "圆柱体", 0.440, -0.040, 0.060),
            (10, "指甲油", "粉色", "圆柱体", 0.440, -0.180, 0.060),
            (11, "眉笔", "棕色", "圆柱体", 0.440, -0.320, 0.140),
            (12, "粉饼", "黑色", "圆柱体", 0.590, 0.220, 0.110),
            (13, "粉饼", "黑色", "圆柱体", 0.590, 0.080, 0.075),
            (14, "粉饼", "粉色", "圆柱体", 0.590, -0.060, 0.075),
            (15, "香水", "白色", "长方体", 0.590, -0.220, 0.120),
            (16, "托盘", "黑色", "长方体", 0.420, 0.500, 0.260, C),
            (17, "托盘", "黑色", "长方体", 0.420, -0.500, 0.260, C),
            (18, "盒子", "白色", "长方体", 0.800, 0.000, 0.240, C),
            (19, "篮子", "粉色", "长方体", 0.780, 0.410, 0.240, C),
            (20, "口红", "红色", "圆柱体", 0.780, -0.030, 0.075),
            (21, "指甲油", "粉色", "圆柱体", 0.820, 0.030, 0.060),
            (22, "粉饼", "黑色", "圆柱体", 0.780, 0.420, 0.075),
        ]),
    "zh_diaoju": ("zh",
        "blind set 30: 钓具摊 (Chinese values). Front row 5 鱼漂 红/红/黄/红/绿; row 2 渔轮 大黑 6 / 小黑 7 / "
        "小银 8 + 灰铅坠 9; row 3 假饵 绿/粉/绿 + 白鱼线 13. TWO GREEN 盒子 on the left at the same y, front "
        "(14) and back (15, holding a 粉假饵 18 and a 红鱼漂 19); 白桶 front right (16, holding a 黄鱼漂 20); "
        "黄托盘 back right (17).",
        [
            (1, "鱼漂", "红色", "圆柱体", 0.300, 0.220, 0.045),
            (2, "鱼漂", "红色", "圆柱体", 0.300, 0.110, 0.045),
            (3, "鱼漂", "黄色", "圆柱体", 0.300, 0.000, 0.045),
            (4, "鱼漂", "红色", "圆柱体", 0.300, -0.110, 0.045),
            (5, "鱼漂", "绿色", "圆柱体", 0.300, -0.220, 0.045),
            (6, "渔轮", "黑色", "圆柱体", 0.450, 0.220, 0.130),
            (7, "渔轮", "黑色", "圆柱体", 0.450, 0.070, 0.085),
            (8, "渔轮", "银色", "圆柱体", 0.450, -0.080, 0.085),
            (9, "铅坠", "灰色", "球体", 0.450, -0.230, 0.035),
            (10, "假饵", "绿色", "长方体", 0.600, 0.200, 0.070),
            (11, "假饵", "粉色", "长方体", 0.600, 0.060, 0.070),
            (12, "假饵", "绿色", "长方体", 0.600, -0.080, 0.070),
            (13, "鱼线", "白色", "圆柱体", 0.600, -0.240, 0.080),
            (14, "盒子", "绿色", "长方体", 0.330, 0.460, 0.240, C),
            (15, "盒子", "绿色", "长方体", 0.770, 0.460, 0.240, C),
            (16, "桶", "白色", "圆柱体", 0.540, -0.490, 0.260, C),
            (17, "托盘", "黄色", "长方体", 0.800, -0.200, 0.260, C),
            (18, "假饵", "粉色", "长方体", 0.750, 0.440, 0.070),
            (19, "鱼漂", "红色", "圆柱体", 0.790, 0.490, 0.045),
            (20, "鱼漂", "黄色", "圆柱体", 0.530, -0.480, 0.045),
        ]),
}


def z_of(size, container):
    return 0.650 if container else 0.625 + size / 2


def write_all():
    os.makedirs(OUT, exist_ok=True)
    for name, (lang, comment, rows) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', "<!-- %s -->" % comment,
                 '<semantic_map frame="robot">']
        for r in rows:
            oid, nm, col, shp, x, y, size = r[:7]
            cont = len(r) > 7 and r[7]
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" '
                         'z="%.4f" size="%.3f"/>' % (oid, nm, col, shp, x, y, z_of(size, cont), size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        print("wrote", name, len(rows))


if __name__ == "__main__":
    write_all()
