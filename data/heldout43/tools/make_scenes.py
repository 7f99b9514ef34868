"""Writes the five blind-set-43 maps (contracts section 1).

Objects sit on the table: z = 0.625 + size/2; containers: z = 0.650.
Robot frame (REP 103): x forward, y left.  Run from /work/blind43:
    python tools/make_scenes.py
"""
import os

CONTAINERS = {"bin", "tray", "box", "basket", "bowl", "bucket",
              "垃圾桶", "托盘", "盒子", "篮子", "碗", "桶"}

# (id, name, color, shape, x, y, size)
SCENES = {
    "hub_bench": (
        "blind set 43: bicycle hub bench, crowded (16 loose). Front row 5 cleats "
        "black/red/black/black/red; row 2 hubs big silver 6 / small silver 7 / small black 8, "
        "silver derailleur 9; row 3 lube red 10 / blue 11, yellow grease 12, black brake 13, "
        "silver axle 14; back row ferrules silver 15 / black 16. TWO RED BINS front left (17) "
        "and front right (18); grey tray back left (19) holding a black cleat 21 and a small "
        "silver hub 22; black box back right (20).",
        [
            (1, "cleat", "black", "box", 0.290, 0.250, 0.060),
            (2, "cleat", "red", "box", 0.290, 0.125, 0.060),
            (3, "cleat", "black", "box", 0.290, 0.000, 0.060),
            (4, "cleat", "black", "box", 0.290, -0.125, 0.060),
            (5, "cleat", "red", "box", 0.290, -0.250, 0.060),
            (6, "hub", "silver", "cylinder", 0.440, 0.230, 0.110),
            (7, "hub", "silver", "cylinder", 0.440, 0.090, 0.070),
            (8, "hub", "black", "cylinder", 0.440, -0.050, 0.070),
            (9, "derailleur", "silver", "box", 0.440, -0.200, 0.100),
            (10, "lube", "red", "cylinder", 0.590, 0.230, 0.120),
            (11, "lube", "blue", "cylinder", 0.590, 0.090, 0.120),
            (12, "grease", "yellow", "cylinder", 0.590, -0.050, 0.090),
            (13, "brake", "black", "box", 0.590, -0.190, 0.130),
            (14, "axle", "silver", "cylinder", 0.590, -0.345, 0.140),
            (15, "ferrule", "silver", "cylinder", 0.730, 0.080, 0.030),
            (16, "ferrule", "black", "cylinder", 0.730, -0.060, 0.030),
            (17, "bin", "red", "cylinder", 0.380, 0.540, 0.260),
            (18, "bin", "red", "cylinder", 0.390, -0.545, 0.260),
            (19, "tray", "grey", "box", 0.790, 0.445, 0.300),
            (20, "box", "black", "box", 0.800, -0.430, 0.260),
            (21, "cleat", "black", "box", 0.760, 0.400, 0.060),
            (22, "hub", "silver", "cylinder", 0.815, 0.495, 0.070),
        ],
    ),
    "wheel_bench": (
        "blind set 43: wheel bench. Front row 4 freewheels silver/black/silver/silver (even, "
        "no middle freewheel; middle silver = 3); row 2 chainrings big black 5 / small black 6 / "
        "small silver 7, white sealant 8; row 3 locks yellow 9 / black 10, black kickstand 11; "
        "back: blue helmet 12. TWO BLUE TRAYS on the right, front (13) and back (14); white "
        "bucket front left (15) holding a silver freewheel 17 and a white sealant 18; green "
        "basket back left (16).",
        [
            (1, "freewheel", "silver", "cylinder", 0.310, 0.210, 0.090),
            (2, "freewheel", "black", "cylinder", 0.310, 0.070, 0.090),
            (3, "freewheel", "silver", "cylinder", 0.310, -0.070, 0.090),
            (4, "freewheel", "silver", "cylinder", 0.310, -0.210, 0.090),
            (5, "chainring", "black", "cylinder", 0.460, 0.230, 0.160),
            (6, "chainring", "black", "cylinder", 0.460, 0.060, 0.110),
            (7, "chainring", "silver", "cylinder", 0.460, -0.090, 0.110),
            (8, "sealant", "white", "cylinder", 0.460, -0.240, 0.120),
            (9, "lock", "yellow", "box", 0.620, 0.220, 0.150),
            (10, "lock", "black", "box", 0.620, 0.040, 0.150),
            (11, "kickstand", "black", "box", 0.620, -0.150, 0.200),
            (12, "helmet", "blue", "sphere", 0.800, -0.020, 0.220),
            (13, "tray", "blue", "box", 0.360, -0.560, 0.280),
            (14, "tray", "blue", "box", 0.770, -0.530, 0.280),
            (15, "bucket", "white", "cylinder", 0.350, 0.550, 0.260),
            (16, "basket", "green", "box", 0.790, 0.430, 0.280),
            (17, "freewheel", "silver", "cylinder", 0.330, 0.520, 0.090),
            (18, "sealant", "white", "cylinder", 0.380, 0.590, 0.120),
        ],
    ),
    "kids_bench": (
        "blind set 43: a child's bike on the bench. Front row 3 horns red/yellow/red + orange "
        "streamer 4; row 2 shifters big black 5 / small black 6 / small grey 7, silver spindle 8; "
        "row 3 mudguards black 9 / green 10, orange pannier 11; back: yellow flag 12. Pink bin "
        "front left (13) holding a red horn 17 and an orange streamer 18; TWO ORANGE BOXES at "
        "the back, left (14) and right (15); grey tray front right (16).",
        [
            (1, "horn", "red", "cylinder", 0.290, 0.220, 0.080),
            (2, "horn", "yellow", "cylinder", 0.290, 0.080, 0.080),
            (3, "horn", "red", "cylinder", 0.290, -0.060, 0.080),
            (4, "streamer", "orange", "box", 0.290, -0.210, 0.120),
            (5, "shifter", "black", "box", 0.450, 0.230, 0.120),
            (6, "shifter", "black", "box", 0.450, 0.090, 0.080),
            (7, "shifter", "grey", "box", 0.450, -0.050, 0.080),
            (8, "spindle", "silver", "cylinder", 0.450, -0.200, 0.100),
            (9, "mudguard", "black", "box", 0.625, 0.210, 0.200),
            (10, "mudguard", "green", "box", 0.625, -0.020, 0.200),
            (11, "pannier", "orange", "box", 0.625, -0.250, 0.180),
            (12, "flag", "yellow", "box", 0.800, 0.060, 0.160),
            (13, "bin", "pink", "cylinder", 0.360, 0.550, 0.260),
            (14, "box", "orange", "box", 0.790, 0.400, 0.250),
            (15, "box", "orange", "box", 0.790, -0.410, 0.250),
            (16, "tray", "grey", "box", 0.370, -0.545, 0.280),
            (17, "horn", "red", "cylinder", 0.340, 0.520, 0.080),
            (18, "streamer", "orange", "box", 0.390, 0.580, 0.120),
        ],
    ),
    "zh_danche": (
        "blind set 43: 单车修理台 (Chinese values, 色 form). Front row 5 补胎片 黑/橙/黑/黑/橙; "
        "row 2 车铃 大银 6 / 小银 7 / 小蓝 8, 黑打气筒 9; row 3 刹车片 黑 10 / 黑 11, 橙链条油 12, "
        "蓝撬胎棒 13. 黄盒子 front left (14) holding a 黑补胎片 18 and an 橙补胎片 19; TWO BLUE "
        "桶 at the back, left (15) and right (16); 橙托盘 front right (17).",
        [
            (1, "补胎片", "黑色", "长方体", 0.300, 0.240, 0.050),
            (2, "补胎片", "橙色", "长方体", 0.300, 0.120, 0.050),
            (3, "补胎片", "黑色", "长方体", 0.300, 0.000, 0.050),
            (4, "补胎片", "黑色", "长方体", 0.300, -0.120, 0.050),
            (5, "补胎片", "橙色", "长方体", 0.300, -0.240, 0.050),
            (6, "车铃", "银色", "圆柱体", 0.450, 0.220, 0.090),
            (7, "车铃", "银色", "圆柱体", 0.450, 0.080, 0.060),
            (8, "车铃", "蓝色", "圆柱体", 0.450, -0.060, 0.060),
            (9, "打气筒", "黑色", "圆柱体", 0.450, -0.240, 0.220),
            (10, "刹车片", "黑色", "长方体", 0.610, 0.200, 0.050),
            (11, "刹车片", "黑色", "长方体", 0.610, 0.070, 0.050),
            (12, "链条油", "橙色", "圆柱体", 0.610, -0.070, 0.110),
            (13, "撬胎棒", "蓝色", "长方体", 0.630, -0.235, 0.120),
            (14, "盒子", "黄色", "长方体", 0.370, 0.540, 0.240),
            (15, "桶", "蓝色", "圆柱体", 0.800, 0.420, 0.240),
            (16, "桶", "蓝色", "圆柱体", 0.800, -0.415, 0.240),
            (17, "托盘", "橙色", "长方体", 0.380, -0.560, 0.280),
            (18, "补胎片", "黑色", "长方体", 0.350, 0.510, 0.050),
            (19, "补胎片", "橙色", "长方体", 0.400, 0.570, 0.050),
        ],
    ),
    "zh_lingjian": (
        "blind set 43: 单车零件 (Chinese values, bare colour form). Front row 4 链扣 金/金/银/金 "
        "(even; middle 金 = 2); row 2 脚踏 大黑 5 / 小黑 6 / 小红 7, 白车灯 8; row 3 把套 红 9 / "
        "蓝 10, 反光片 红 11 / 黄 12; back: 白头盔 13. TWO GREEN 篮子 on the left, front (14) "
        "and back (15); 红碗 front right (16) holding a 红反光片 18 and a small 黑脚踏 19; "
        "白盒子 back right (17).",
        [
            (1, "链扣", "金", "长方体", 0.300, 0.225, 0.040),
            (2, "链扣", "金", "长方体", 0.300, 0.075, 0.040),
            (3, "链扣", "银", "长方体", 0.300, -0.075, 0.040),
            (4, "链扣", "金", "长方体", 0.300, -0.225, 0.040),
            (5, "脚踏", "黑", "长方体", 0.460, 0.230, 0.120),
            (6, "脚踏", "黑", "长方体", 0.460, 0.080, 0.080),
            (7, "脚踏", "红", "长方体", 0.460, -0.070, 0.080),
            (8, "车灯", "白", "圆柱体", 0.460, -0.210, 0.070),
            (9, "把套", "红", "圆柱体", 0.620, 0.190, 0.120),
            (10, "把套", "蓝", "圆柱体", 0.620, 0.040, 0.120),
            (11, "反光片", "红", "长方体", 0.620, -0.100, 0.060),
            (12, "反光片", "黄", "长方体", 0.620, -0.230, 0.060),
            (13, "头盔", "白", "球体", 0.800, -0.030, 0.240),
            (14, "篮子", "绿", "长方体", 0.340, 0.540, 0.260),
            (15, "篮子", "绿", "长方体", 0.760, 0.470, 0.260),
            (16, "碗", "红", "圆柱体", 0.360, -0.530, 0.220),
            (17, "盒子", "白", "长方体", 0.790, -0.430, 0.260),
            (18, "反光片", "红", "长方体", 0.340, -0.510, 0.060),
            (19, "脚踏", "黑", "长方体", 0.390, -0.560, 0.080),
        ],
    ),
}


def z_of(name, size):
    return 0.650 if name in CONTAINERS else 0.625 + size / 2


def write(dirname="scenes"):
    os.makedirs(dirname, exist_ok=True)
    for key, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- " + comment + " -->",
                 '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, size) in objs:
            lines.append(
                f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" '
                f'x="{x:.3f}" y="{y:.3f}" z="{z_of(n, size):.4f}" size="{size:.3f}"/>')
        lines.append("</semantic_map>")
        with open(os.path.join(dirname, key + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write()
