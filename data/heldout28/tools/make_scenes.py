"""Writes the five maps of blind set 28 (throwaway helper).

Objects at z = 0.625 + size/2, containers at z = 0.650 (contracts section 1 format).
Each row: (id, name, color, shape, x, y, size, is_container).
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")

C = True   # container
L = False  # loose / any non-container object

SCENES = {
    "garage_bench": (
        "blind set 28: garage workbench / hardware counter (crowded, 16 loose). Front row 5 screws "
        "silver/black/silver/silver/black; row 2 springs big red 6 / small red 7 / small silver 8, "
        "yellow tape 9; row 3 silver nails 10, 11, red tape 12, blue tape 13, black rivet 14; row 4 "
        "rivets grey 15 / silver 16. TWO GREY BINS front left (17) and front right (18); red box back "
        "left (19) holding a silver screw 21 and a small red spring 22; blue tray back right (20).",
        [
            (1, "screw", "silver", "cylinder", 0.290, 0.260, 0.050, L),
            (2, "screw", "black", "cylinder", 0.290, 0.130, 0.050, L),
            (3, "screw", "silver", "cylinder", 0.290, 0.000, 0.050, L),
            (4, "screw", "silver", "cylinder", 0.290, -0.130, 0.050, L),
            (5, "screw", "black", "cylinder", 0.290, -0.260, 0.050, L),
            (6, "spring", "red", "cylinder", 0.420, 0.240, 0.090, L),
            (7, "spring", "red", "cylinder", 0.420, 0.100, 0.055, L),
            (8, "spring", "silver", "cylinder", 0.420, -0.040, 0.055, L),
            (9, "tape", "yellow", "cylinder", 0.420, -0.190, 0.100, L),
            (10, "nail", "silver", "cylinder", 0.550, 0.230, 0.070, L),
            (11, "nail", "silver", "cylinder", 0.550, 0.090, 0.070, L),
            (12, "tape", "red", "cylinder", 0.550, -0.050, 0.100, L),
            (13, "tape", "blue", "cylinder", 0.550, -0.190, 0.100, L),
            (14, "rivet", "black", "cylinder", 0.550, -0.330, 0.040, L),
            (15, "rivet", "grey", "cylinder", 0.690, 0.080, 0.040, L),
            (16, "rivet", "silver", "cylinder", 0.690, -0.080, 0.040, L),
            (17, "bin", "grey", "box", 0.330, 0.560, 0.240, C),
            (18, "bin", "grey", "box", 0.330, -0.560, 0.240, C),
            (19, "box", "red", "box", 0.772, 0.418, 0.260, C),
            (20, "tray", "blue", "box", 0.790, -0.380, 0.280, C),
            (21, "screw", "silver", "cylinder", 0.752, 0.398, 0.050, L),
            (22, "spring", "red", "cylinder", 0.792, 0.458, 0.055, L),
        ],
    ),
    "pantry_shelf": (
        "blind set 28: pantry shelf (13 loose). Front row 5 spice pouches red/green/red/orange/red; "
        "row 2 canisters big white 6 / small white 7 / small green 8, yellow honey 9; row 3 brown "
        "vinegars 10, 11, white sack 12, yellow noodles 13. Brown box (crate) front left (14) holding "
        "a red pouch 18 and a small white canister 19; green basket front right (15); TWO BROWN "
        "BASKETS at the back, left (16) and right (17).",
        [
            (1, "pouch", "red", "box", 0.300, 0.240, 0.060, L),
            (2, "pouch", "green", "box", 0.300, 0.120, 0.060, L),
            (3, "pouch", "red", "box", 0.300, 0.000, 0.060, L),
            (4, "pouch", "orange", "box", 0.300, -0.120, 0.060, L),
            (5, "pouch", "red", "box", 0.300, -0.240, 0.060, L),
            (6, "canister", "white", "cylinder", 0.435, 0.230, 0.150, L),
            (7, "canister", "white", "cylinder", 0.435, 0.090, 0.090, L),
            (8, "canister", "green", "cylinder", 0.435, -0.050, 0.090, L),
            (9, "honey", "yellow", "cylinder", 0.435, -0.200, 0.100, L),
            (10, "vinegar", "brown", "cylinder", 0.570, 0.190, 0.140, L),
            (11, "vinegar", "brown", "cylinder", 0.570, 0.040, 0.140, L),
            (12, "sack", "white", "box", 0.570, -0.110, 0.160, L),
            (13, "noodles", "yellow", "box", 0.570, -0.260, 0.120, L),
            (14, "box", "brown", "box", 0.352, 0.533, 0.260, C),
            (15, "basket", "green", "box", 0.340, -0.540, 0.260, C),
            (16, "basket", "brown", "box", 0.780, 0.360, 0.260, C),
            (17, "basket", "brown", "box", 0.780, -0.360, 0.260, C),
            (18, "pouch", "red", "box", 0.332, 0.503, 0.060, L),
            (19, "canister", "white", "cylinder", 0.382, 0.563, 0.090, L),
        ],
    ),
    "art_class": (
        "blind set 28: school art-class table (15 loose). Front row 4 paint pots blue/yellow/blue/red "
        "(even, no middle pot); row 2 brushes big brown 5 / small brown 6 / small white 7, yellow "
        "roller 8; row 3 pastels pink/pink/blue/pink/purple (middle pink = 10, middle of the row = "
        "11); row 4 stencils green 14 / orange 15. Blue bucket front left (18) holding a small brown "
        "brush 20; yellow box back left (19) holding a pink pastel 21; TWO WHITE TRAYS on the right, "
        "front (16) and back (17).",
        [
            (1, "pot", "blue", "cylinder", 0.305, 0.200, 0.080, L),
            (2, "pot", "yellow", "cylinder", 0.305, 0.070, 0.080, L),
            (3, "pot", "blue", "cylinder", 0.305, -0.060, 0.080, L),
            (4, "pot", "red", "cylinder", 0.305, -0.190, 0.080, L),
            (5, "brush", "brown", "cylinder", 0.440, 0.230, 0.200, L),
            (6, "brush", "brown", "cylinder", 0.440, 0.080, 0.130, L),
            (7, "brush", "white", "cylinder", 0.440, -0.070, 0.130, L),
            (8, "roller", "yellow", "cylinder", 0.440, -0.220, 0.150, L),
            (9, "pastel", "pink", "cylinder", 0.575, 0.240, 0.060, L),
            (10, "pastel", "pink", "cylinder", 0.575, 0.120, 0.060, L),
            (11, "pastel", "blue", "cylinder", 0.575, 0.000, 0.060, L),
            (12, "pastel", "pink", "cylinder", 0.575, -0.120, 0.060, L),
            (13, "pastel", "purple", "cylinder", 0.575, -0.240, 0.060, L),
            (14, "stencil", "green", "box", 0.700, 0.060, 0.120, L),
            (15, "stencil", "orange", "box", 0.700, -0.090, 0.120, L),
            (16, "tray", "white", "box", 0.335, -0.545, 0.280, C),
            (17, "tray", "white", "box", 0.765, -0.420, 0.280, C),
            (18, "bucket", "blue", "cylinder", 0.345, 0.545, 0.220, C),
            (19, "box", "yellow", "box", 0.770, 0.420, 0.240, C),
            (20, "brush", "brown", "cylinder", 0.350, 0.520, 0.130, L),
            (21, "pastel", "pink", "cylinder", 0.750, 0.400, 0.060, L),
        ],
    ),
    "zh_wujinhang": (
        "blind set 28: 五金行柜台 (Chinese values, 14 loose). Front row 5 螺帽 银/银/黑/银/黑 (middle "
        "银 = 2, middle of the row = 3); row 2 华司 大银 6 / 小银 7 / 小黑 8, 黄胶带 9; row 3 银铁钉 "
        "10, 11, 弹簧 大红 12 / 小红 13; 白挂勾 14 at the back. TWO BLUE 盒子 front left (15) and front "
        "right (16); 白托盘 back left (17) holding a 银螺帽 19 and a 银铁钉 20; 红桶 back right (18).",
        [
            (1, "螺帽", "银色", "圆柱体", 0.295, 0.240, 0.045, L),
            (2, "螺帽", "银色", "圆柱体", 0.295, 0.120, 0.045, L),
            (3, "螺帽", "黑色", "圆柱体", 0.295, 0.000, 0.045, L),
            (4, "螺帽", "银色", "圆柱体", 0.295, -0.120, 0.045, L),
            (5, "螺帽", "黑色", "圆柱体", 0.295, -0.240, 0.045, L),
            (6, "华司", "银色", "圆柱体", 0.430, 0.220, 0.070, L),
            (7, "华司", "银色", "圆柱体", 0.430, 0.090, 0.040, L),
            (8, "华司", "黑色", "圆柱体", 0.430, -0.040, 0.040, L),
            (9, "胶带", "黄色", "圆柱体", 0.430, -0.190, 0.110, L),
            (10, "铁钉", "银色", "圆柱体", 0.565, 0.200, 0.070, L),
            (11, "铁钉", "银色", "圆柱体", 0.565, 0.060, 0.070, L),
            (12, "弹簧", "红色", "圆柱体", 0.565, -0.080, 0.090, L),
            (13, "弹簧", "红色", "圆柱体", 0.565, -0.220, 0.055, L),
            (14, "挂勾", "白色", "长方体", 0.690, -0.020, 0.080, L),
            (15, "盒子", "蓝色", "长方体", 0.335, 0.545, 0.250, C),
            (16, "盒子", "蓝色", "长方体", 0.335, -0.545, 0.250, C),
            (17, "托盘", "白色", "长方体", 0.780, 0.380, 0.280, C),
            (18, "桶", "红色", "圆柱体", 0.785, -0.390, 0.240, C),
            (19, "螺帽", "银色", "圆柱体", 0.760, 0.360, 0.045, L),
            (20, "铁钉", "银色", "圆柱体", 0.800, 0.410, 0.070, L),
        ],
    ),
    "zh_bangongzhuo": (
        "blind set 28: 办公桌 (Chinese values, 13 loose). Front row 5 原子笔 蓝/蓝/红/黑/蓝 (middle 蓝 = "
        "2, middle of the row = 3); row 2 马克杯 大白 6 / 小白 7 / 小绿 8, 黄便利贴 9; row 3 便利贴 "
        "粉 10 / 黄 11, 白立可带 12, 黑订书机 13. TWO BLACK 托盘 on the left, front (14) and back "
        "(15); 绿盒子 front right (16); 灰垃圾桶 back right (17). The front 托盘 holds a 黄便利贴 18 and "
        "a 红原子笔 19.",
        [
            (1, "原子笔", "蓝色", "圆柱体", 0.300, 0.240, 0.140, L),
            (2, "原子笔", "蓝色", "圆柱体", 0.300, 0.120, 0.140, L),
            (3, "原子笔", "红色", "圆柱体", 0.300, 0.000, 0.140, L),
            (4, "原子笔", "黑色", "圆柱体", 0.300, -0.120, 0.140, L),
            (5, "原子笔", "蓝色", "圆柱体", 0.300, -0.240, 0.140, L),
            (6, "马克杯", "白色", "圆柱体", 0.440, 0.220, 0.120, L),
            (7, "马克杯", "白色", "圆柱体", 0.440, 0.080, 0.085, L),
            (8, "马克杯", "绿色", "圆柱体", 0.440, -0.060, 0.085, L),
            (9, "便利贴", "黄色", "长方体", 0.440, -0.200, 0.076, L),
            (10, "便利贴", "粉色", "长方体", 0.580, 0.200, 0.076, L),
            (11, "便利贴", "黄色", "长方体", 0.580, 0.070, 0.076, L),
            (12, "立可带", "白色", "长方体", 0.580, -0.060, 0.090, L),
            (13, "订书机", "黑色", "长方体", 0.580, -0.210, 0.150, L),
            (14, "托盘", "黑色", "长方体", 0.340, 0.540, 0.280, C),
            (15, "托盘", "黑色", "长方体", 0.760, 0.420, 0.280, C),
            (16, "盒子", "绿色", "长方体", 0.340, -0.540, 0.260, C),
            (17, "垃圾桶", "灰色", "圆柱体", 0.770, -0.400, 0.240, C),
            (18, "便利贴", "黄色", "长方体", 0.320, 0.510, 0.076, L),
            (19, "原子笔", "红色", "圆柱体", 0.360, 0.570, 0.140, L),
        ],
    ),
}


def write(name, comment, rows):
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->",
             '<semantic_map frame="robot">']
    for oid, nm, col, shape, x, y, size, cont in rows:
        z = 0.650 if cont else 0.625 + size / 2
        lines.append(
            f'  <object id="{oid}" name="{nm}" color="{col}" shape="{shape}" '
            f'x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{size:.3f}"/>')
    lines.append("</semantic_map>")
    with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, rows) in SCENES.items():
        write(name, comment, rows)
        print("wrote", name, len(rows), "objects")
