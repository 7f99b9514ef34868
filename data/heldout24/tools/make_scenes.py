#!/usr/bin/env python3
"""Write the five semantic maps of blind set 24 (contracts §1).

Loose objects stand at z = 0.625 + size/2 (also those inside a container); containers at
z = 0.650.  Rows are lines of loose objects at one x.  Run from the set's folder:

    python tools/make_scenes.py
"""
from pathlib import Path

C = "container"

# (id, name, color, shape, x, y, size[, C])
SCENES = {
    "flower_bench": (
        "blind set 24: florist's bench. Front row 5 roses red/white/red/pink/red (one size); "
        "row 2 tulips yellow/red/yellow, blue vases big 9 / small 10; row 3 ribbons red/white, "
        "flowerpots big brown 13 / small brown 14 / small white 15. TWO GREEN BUCKETS at the back, "
        "left (16, holding a yellow tulip 22) and right (17); brown basket front right (18, "
        "holding a red rose 20 and a white ribbon 21); white box front left (19).",
        [
            (1, "rose", "red", "cylinder", 0.290, 0.250, 0.180),
            (2, "rose", "white", "cylinder", 0.290, 0.125, 0.180),
            (3, "rose", "red", "cylinder", 0.290, 0.000, 0.180),
            (4, "rose", "pink", "cylinder", 0.290, -0.125, 0.180),
            (5, "rose", "red", "cylinder", 0.290, -0.250, 0.180),
            (6, "tulip", "yellow", "cylinder", 0.445, 0.250, 0.160),
            (7, "tulip", "red", "cylinder", 0.445, 0.110, 0.160),
            (8, "tulip", "yellow", "cylinder", 0.445, -0.030, 0.160),
            (9, "vase", "blue", "cylinder", 0.445, -0.180, 0.240),
            (10, "vase", "blue", "cylinder", 0.445, -0.340, 0.150),
            (11, "ribbon", "red", "cylinder", 0.600, 0.260, 0.080),
            (12, "ribbon", "white", "cylinder", 0.600, 0.120, 0.080),
            (13, "flowerpot", "brown", "cylinder", 0.600, -0.030, 0.180),
            (14, "flowerpot", "brown", "cylinder", 0.600, -0.180, 0.110),
            (15, "flowerpot", "white", "cylinder", 0.600, -0.320, 0.110),
            (16, "bucket", "green", "cylinder", 0.770, 0.400, 0.280, C),
            (17, "bucket", "green", "cylinder", 0.770, -0.400, 0.280, C),
            (18, "basket", "brown", "box", 0.330, -0.560, 0.300, C),
            (19, "box", "white", "box", 0.340, 0.540, 0.260, C),
            (20, "rose", "red", "cylinder", 0.300, -0.520, 0.180),
            (21, "ribbon", "white", "cylinder", 0.370, -0.600, 0.080),
            (22, "tulip", "yellow", "cylinder", 0.780, 0.430, 0.160),
        ],
    ),
    "stationery_shop": (
        "blind set 24: stationery shop counter, crowded (16 loose). Front row 6 markers "
        "black/red/black/blue/red/black (one size, even row); row 2 black staplers big 7 / small 8, "
        "small red stapler 9, erasers pink/white; row 3 rulers yellow/blue, red notebooks big 14 / "
        "small 15, small green notebook 16. TWO BLUE TRAYS on the right, front (17) and back (18), "
        "same y; black box front left (19); red bin back left (20) holding a black marker 21 and "
        "a pink eraser 22.",
        [
            (1, "marker", "black", "cylinder", 0.300, 0.300, 0.130),
            (2, "marker", "red", "cylinder", 0.300, 0.180, 0.130),
            (3, "marker", "black", "cylinder", 0.300, 0.060, 0.130),
            (4, "marker", "blue", "cylinder", 0.300, -0.060, 0.130),
            (5, "marker", "red", "cylinder", 0.300, -0.180, 0.130),
            (6, "marker", "black", "cylinder", 0.300, -0.300, 0.130),
            (7, "stapler", "black", "box", 0.450, 0.260, 0.170),
            (8, "stapler", "black", "box", 0.450, 0.110, 0.110),
            (9, "stapler", "red", "box", 0.450, -0.040, 0.110),
            (10, "eraser", "pink", "box", 0.450, -0.180, 0.050),
            (11, "eraser", "white", "box", 0.450, -0.300, 0.050),
            (12, "ruler", "yellow", "box", 0.610, 0.250, 0.300),
            (13, "ruler", "blue", "box", 0.610, 0.080, 0.300),
            (14, "notebook", "red", "box", 0.610, -0.080, 0.250),
            (15, "notebook", "red", "box", 0.610, -0.230, 0.150),
            (16, "notebook", "green", "box", 0.610, -0.380, 0.150),
            (17, "tray", "blue", "box", 0.320, -0.540, 0.300, C),
            (18, "tray", "blue", "box", 0.760, -0.540, 0.300, C),
            (19, "box", "black", "box", 0.380, 0.550, 0.260, C),
            (20, "bin", "red", "cylinder", 0.780, 0.420, 0.260, C),
            (21, "marker", "black", "cylinder", 0.760, 0.390, 0.130),
            (22, "eraser", "pink", "box", 0.800, 0.450, 0.050),
        ],
    ),
    "camp_table": (
        "blind set 24: camping table. Front row 4 tent pegs silver/silver/orange/silver (even); "
        "row 2 black torches big 5 / small 6, small yellow torch 7, mugs green/blue/green; row 3 "
        "green canteens big 11 / small 12, small grey canteen 13. Green bucket front right (14, "
        "holding a green mug 18 and a silver peg 19); TWO YELLOW BINS at the back, left (15) and "
        "right (16); orange tray front left (17).",
        [
            (1, "peg", "silver", "other", 0.310, 0.210, 0.150),
            (2, "peg", "silver", "other", 0.310, 0.070, 0.150),
            (3, "peg", "orange", "other", 0.310, -0.070, 0.150),
            (4, "peg", "silver", "other", 0.310, -0.210, 0.150),
            (5, "torch", "black", "cylinder", 0.460, 0.300, 0.220),
            (6, "torch", "black", "cylinder", 0.460, 0.150, 0.130),
            (7, "torch", "yellow", "cylinder", 0.460, 0.010, 0.130),
            (8, "mug", "green", "cylinder", 0.460, -0.130, 0.090),
            (9, "mug", "blue", "cylinder", 0.460, -0.260, 0.090),
            (10, "mug", "green", "cylinder", 0.460, -0.390, 0.090),
            (11, "canteen", "green", "cylinder", 0.620, 0.240, 0.240),
            (12, "canteen", "green", "cylinder", 0.620, 0.080, 0.160),
            (13, "canteen", "grey", "cylinder", 0.620, -0.080, 0.160),
            (14, "bucket", "green", "cylinder", 0.330, -0.550, 0.280, C),
            (15, "bin", "yellow", "cylinder", 0.780, 0.390, 0.260, C),
            (16, "bin", "yellow", "cylinder", 0.780, -0.390, 0.260, C),
            (17, "tray", "orange", "box", 0.330, 0.550, 0.300, C),
            (18, "mug", "green", "cylinder", 0.310, -0.520, 0.090),
            (19, "peg", "silver", "other", 0.360, -0.580, 0.150),
        ],
    ),
    "zh_bingqilin": (
        "blind set 24: 冰淇淋店 (Chinese values). Front row 5 甜筒 棕/粉/棕/棕/粉 (one size); row 2 "
        "挖球器 大银 6 / 小银 7 / 小红 8, 彩糖罐 粉/黄; row 3 勺子 白/白/粉, 黄华夫饼. TWO PINK 碗 "
        "in front, left (15) and right (16); 白托盘 back left (17) holding a 棕甜筒 19 and a 白勺子 "
        "20; 蓝盒子 back right (18).",
        [
            (1, "甜筒", "棕色", "圆锥体", 0.295, 0.250, 0.120),
            (2, "甜筒", "粉色", "圆锥体", 0.295, 0.125, 0.120),
            (3, "甜筒", "棕色", "圆锥体", 0.295, 0.000, 0.120),
            (4, "甜筒", "棕色", "圆锥体", 0.295, -0.125, 0.120),
            (5, "甜筒", "粉色", "圆锥体", 0.295, -0.250, 0.120),
            (6, "挖球器", "银色", "其他", 0.450, 0.250, 0.200),
            (7, "挖球器", "银色", "其他", 0.450, 0.110, 0.140),
            (8, "挖球器", "红色", "其他", 0.450, -0.030, 0.140),
            (9, "彩糖罐", "粉色", "圆柱体", 0.450, -0.170, 0.100),
            (10, "彩糖罐", "黄色", "圆柱体", 0.450, -0.300, 0.100),
            (11, "勺子", "白色", "其他", 0.605, 0.230, 0.120),
            (12, "勺子", "白色", "其他", 0.605, 0.090, 0.120),
            (13, "勺子", "粉色", "其他", 0.605, -0.050, 0.120),
            (14, "华夫饼", "黄色", "长方体", 0.605, -0.200, 0.120),
            (15, "碗", "粉色", "圆柱体", 0.330, 0.540, 0.240, C),
            (16, "碗", "粉色", "圆柱体", 0.330, -0.540, 0.240, C),
            (17, "托盘", "白色", "长方体", 0.770, 0.400, 0.300, C),
            (18, "盒子", "蓝色", "长方体", 0.780, -0.410, 0.260, C),
            (19, "甜筒", "棕色", "圆锥体", 0.750, 0.380, 0.120),
            (20, "勺子", "白色", "其他", 0.800, 0.430, 0.120),
        ],
    ),
    "zh_huadian": (
        "blind set 24: 花店 (Chinese values). Front row 4 郁金香 红/黄/红/紫 (one size, even); row 2 "
        "玫瑰 大红 5 / 小红 6 / 小白 7, 白满天星, 紫丝带; row 3 花瓶 蓝/白/蓝 (one size), 棕花盆. TWO "
        "RED 桶 on the left at the same y, front (14) and back (15); 绿篮子 front right (16) holding "
        "a 红郁金香 18 and a 紫丝带 19; 白盒子 back right (17).",
        [
            (1, "郁金香", "红色", "圆柱体", 0.310, 0.210, 0.160),
            (2, "郁金香", "黄色", "圆柱体", 0.310, 0.070, 0.160),
            (3, "郁金香", "红色", "圆柱体", 0.310, -0.070, 0.160),
            (4, "郁金香", "紫色", "圆柱体", 0.310, -0.210, 0.160),
            (5, "玫瑰", "红色", "圆柱体", 0.465, 0.270, 0.260),
            (6, "玫瑰", "红色", "圆柱体", 0.465, 0.120, 0.160),
            (7, "玫瑰", "白色", "圆柱体", 0.465, -0.020, 0.160),
            (8, "满天星", "白色", "其他", 0.465, -0.160, 0.150),
            (9, "丝带", "紫色", "圆柱体", 0.465, -0.300, 0.080),
            (10, "花瓶", "蓝色", "圆柱体", 0.625, 0.220, 0.200),
            (11, "花瓶", "白色", "圆柱体", 0.625, 0.070, 0.200),
            (12, "花瓶", "蓝色", "圆柱体", 0.625, -0.080, 0.200),
            (13, "花盆", "棕色", "圆柱体", 0.625, -0.230, 0.160),
            (14, "桶", "红色", "圆柱体", 0.330, 0.480, 0.260, C),
            (15, "桶", "红色", "圆柱体", 0.780, 0.480, 0.280, C),
            (16, "篮子", "绿色", "长方体", 0.340, -0.530, 0.300, C),
            (17, "盒子", "白色", "长方体", 0.780, -0.420, 0.260, C),
            (18, "郁金香", "红色", "圆柱体", 0.310, -0.500, 0.160),
            (19, "丝带", "紫色", "圆柱体", 0.380, -0.570, 0.080),
        ],
    ),
}


def render(comment, objs):
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->",
             '<semantic_map frame="robot">']
    for o in objs:
        oid, name, color, shape, x, y, size = o[:7]
        z = 0.650 if len(o) > 7 else 0.625 + size / 2
        lines.append(f'  <object id="{oid}" name="{name}" color="{color}" shape="{shape}" '
                     f'x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{size:.3f}"/>')
    lines.append("</semantic_map>")
    return "\n".join(lines) + "\n"


def main():
    out = Path(__file__).resolve().parent.parent / "scenes"
    out.mkdir(exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        (out / f"{name}.xml").write_text(render(comment, objs), encoding="utf-8")
        print("wrote", out / f"{name}.xml")


if __name__ == "__main__":
    main()
