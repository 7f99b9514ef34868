#!/usr/bin/env python3
"""Write the five maps of blind set 22 (contracts §1). Objects at z = 0.625 + size/2,
containers at z = 0.650. Throwaway helper; the tables below are the scenes."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")

CONTAINERS = {"tray", "box", "bucket", "bowl", "basket", "bin",
              "托盘", "盒子", "桶", "碗", "篮子", "垃圾桶"}

# id, name, color, shape, x, y, size
SCENES = {
    "art_table": ("primary-school art table (crowded, 14 loose). Front row 5 crayons red/blue/red/yellow/blue; "
                  "row 2 pompoms big pink 6 / small pink 7 / small yellow 8, pots big red 9 / small red 10; "
                  "row 3 paintbrushes yellow 11 / blue 12, white palette 13, white chalk 14. TWO YELLOW TRAYS "
                  "front left (15) and front right (16); red box back left (17) holding a blue crayon 19 and a "
                  "small yellow pompom 20; blue bucket back right (18).", [
        (1, "crayon", "red", "cylinder", 0.290, 0.255, 0.090),
        (2, "crayon", "blue", "cylinder", 0.290, 0.125, 0.090),
        (3, "crayon", "red", "cylinder", 0.290, -0.005, 0.090),
        (4, "crayon", "yellow", "cylinder", 0.290, -0.135, 0.090),
        (5, "crayon", "blue", "cylinder", 0.290, -0.265, 0.090),
        (6, "pompom", "pink", "sphere", 0.440, 0.250, 0.080),
        (7, "pompom", "pink", "sphere", 0.440, 0.120, 0.045),
        (8, "pompom", "yellow", "sphere", 0.440, -0.010, 0.045),
        (9, "pot", "red", "cylinder", 0.440, -0.150, 0.110),
        (10, "pot", "red", "cylinder", 0.440, -0.285, 0.070),
        (11, "paintbrush", "yellow", "cylinder", 0.590, 0.235, 0.180),
        (12, "paintbrush", "blue", "cylinder", 0.590, 0.085, 0.180),
        (13, "palette", "white", "box", 0.590, -0.080, 0.220),
        (14, "chalk", "white", "box", 0.590, -0.235, 0.080),
        (15, "tray", "yellow", "box", 0.335, 0.565, 0.260),
        (16, "tray", "yellow", "box", 0.335, -0.575, 0.260),
        (17, "box", "red", "box", 0.785, 0.405, 0.260),
        (18, "bucket", "blue", "cylinder", 0.790, -0.415, 0.240),
        (19, "crayon", "blue", "cylinder", 0.765, 0.435, 0.090),
        (20, "pompom", "yellow", "sphere", 0.805, 0.370, 0.045),
    ]),
    "fish_counter": ("fishmonger's counter (15 loose). Front row prawns pink/grey/pink/pink + 2 yellow lemon "
                     "wedges; row 2 scallops big white 7 / small white 8 / small orange 9, clams brown 10 / white 11; "
                     "row 3 brown cockle, red crayfish, white cuttlefish, silver herring. White box front left (16) "
                     "holding a pink prawn 20 and a white clam 21; grey bucket front right (17); TWO BLUE BOWLS at "
                     "the back, left (18) and right (19).", [
        (1, "prawn", "pink", "cylinder", 0.300, 0.270, 0.070),
        (2, "prawn", "grey", "cylinder", 0.300, 0.150, 0.070),
        (3, "prawn", "pink", "cylinder", 0.300, 0.030, 0.070),
        (4, "prawn", "pink", "cylinder", 0.300, -0.090, 0.070),
        (5, "lemon", "yellow", "wedge", 0.300, -0.210, 0.050),
        (6, "lemon", "yellow", "wedge", 0.300, -0.330, 0.050),
        (7, "scallop", "white", "sphere", 0.450, 0.250, 0.100),
        (8, "scallop", "white", "sphere", 0.450, 0.110, 0.065),
        (9, "scallop", "orange", "sphere", 0.450, -0.030, 0.065),
        (10, "clam", "brown", "sphere", 0.450, -0.170, 0.060),
        (11, "clam", "white", "sphere", 0.450, -0.300, 0.060),
        (12, "cockle", "brown", "sphere", 0.610, 0.200, 0.050),
        (13, "crayfish", "red", "box", 0.610, 0.060, 0.150),
        (14, "cuttlefish", "white", "box", 0.610, -0.100, 0.200),
        (15, "herring", "silver", "box", 0.610, -0.270, 0.240),
        (16, "box", "white", "box", 0.350, 0.590, 0.260),
        (17, "bucket", "grey", "cylinder", 0.360, -0.600, 0.240),
        (18, "bowl", "blue", "cylinder", 0.800, 0.380, 0.220),
        (19, "bowl", "blue", "cylinder", 0.800, -0.400, 0.220),
        (20, "prawn", "pink", "cylinder", 0.330, 0.610, 0.070),
        (21, "clam", "white", "sphere", 0.380, 0.560, 0.060),
    ]),
    "bath_cabinet": ("bathroom cabinet (14 loose). Front row 5 toothbrushes green/white/blue/green/green; row 2 "
                     "soaps big pink 6 / small pink 7 / small white 8, razors blue 9 / black 10; row 3 cotton pads "
                     "white 11 / white 12 / pink 13, silver mirror 14. TWO GREEN BASKETS on the left at the same y, "
                     "front (15) and back (16); white bin front right (17) holding a white pad 19 and a small pink "
                     "soap 20; pink tray back right (18).", [
        (1, "toothbrush", "green", "cylinder", 0.310, 0.265, 0.180),
        (2, "toothbrush", "white", "cylinder", 0.310, 0.135, 0.180),
        (3, "toothbrush", "blue", "cylinder", 0.310, 0.005, 0.180),
        (4, "toothbrush", "green", "cylinder", 0.310, -0.125, 0.180),
        (5, "toothbrush", "green", "cylinder", 0.310, -0.255, 0.180),
        (6, "soap", "pink", "box", 0.465, 0.245, 0.100),
        (7, "soap", "pink", "box", 0.465, 0.110, 0.065),
        (8, "soap", "white", "box", 0.465, -0.025, 0.065),
        (9, "razor", "blue", "box", 0.465, -0.165, 0.150),
        (10, "razor", "black", "box", 0.465, -0.300, 0.150),
        (11, "pad", "white", "cylinder", 0.625, 0.215, 0.060),
        (12, "pad", "white", "cylinder", 0.625, 0.095, 0.060),
        (13, "pad", "pink", "cylinder", 0.625, -0.025, 0.060),
        (14, "mirror", "silver", "cylinder", 0.625, -0.190, 0.160),
        (15, "basket", "green", "box", 0.340, 0.570, 0.260),
        (16, "basket", "green", "box", 0.775, 0.570, 0.260),
        (17, "bin", "white", "cylinder", 0.350, -0.590, 0.260),
        (18, "tray", "pink", "box", 0.790, -0.410, 0.280),
        (19, "pad", "white", "cylinder", 0.330, -0.565, 0.060),
        (20, "soap", "pink", "box", 0.380, -0.620, 0.065),
    ]),
    "zh_yushi": ("浴室柜 (Chinese values, 14 loose). 前排牙刷 蓝/蓝/白/蓝/绿 (一样大); 第二排肥皂 大白 6 / 小白 7 / 小绿 8, "
                 "刮胡刀 黑 9 / 蓝 10; 第三排化妆棉 白 11 / 白 12, 白棉花棒 13, 红牙膏 14. 白色垃圾桶 左前 (15), 里面有化妆棉 19 "
                 "和棉花棒 20; 黄色托盘 右前 (16), 里面有一支蓝色牙刷 21; 两个蓝色篮子在后面, 左 (17) 右 (18).", [
        (1, "牙刷", "蓝色", "圆柱体", 0.300, 0.250, 0.170),
        (2, "牙刷", "蓝色", "圆柱体", 0.300, 0.120, 0.170),
        (3, "牙刷", "白色", "圆柱体", 0.300, -0.010, 0.170),
        (4, "牙刷", "蓝色", "圆柱体", 0.300, -0.140, 0.170),
        (5, "牙刷", "绿色", "圆柱体", 0.300, -0.270, 0.170),
        (6, "肥皂", "白色", "长方体", 0.455, 0.240, 0.095),
        (7, "肥皂", "白色", "长方体", 0.455, 0.110, 0.060),
        (8, "肥皂", "绿色", "长方体", 0.455, -0.020, 0.060),
        (9, "刮胡刀", "黑色", "长方体", 0.455, -0.160, 0.140),
        (10, "刮胡刀", "蓝色", "长方体", 0.455, -0.300, 0.140),
        (11, "化妆棉", "白色", "圆柱体", 0.610, 0.190, 0.055),
        (12, "化妆棉", "白色", "圆柱体", 0.610, 0.070, 0.055),
        (13, "棉花棒", "白色", "圆柱体", 0.610, -0.060, 0.070),
        (14, "牙膏", "红色", "圆柱体", 0.610, -0.220, 0.170),
        (15, "垃圾桶", "白色", "圆柱体", 0.340, 0.580, 0.240),
        (16, "托盘", "黄色", "长方体", 0.355, -0.585, 0.260),
        (17, "篮子", "蓝色", "长方体", 0.790, 0.390, 0.260),
        (18, "篮子", "蓝色", "长方体", 0.790, -0.400, 0.260),
        (19, "化妆棉", "白色", "圆柱体", 0.320, 0.560, 0.055),
        (20, "棉花棒", "白色", "圆柱体", 0.365, 0.605, 0.070),
        (21, "牙刷", "蓝色", "圆柱体", 0.335, -0.560, 0.170),
    ]),
    "zh_haixian": ("海鲜摊 (Chinese values, 14 loose). 前排蛤蜊 白/棕/棕/白/白 (一样大); 第二排草虾 大灰 6 / 小灰 7 / 小红 8, "
                   "扇贝 白 9 / 橙 10; 第三排柠檬 黄 11 / 绿 12, 白花枝 13, 红螃蟹 14. 两个白色盒子在前面, 左 (15) 右 (16); "
                   "红色的桶 左后 (17), 里面有一只灰色小草虾 19 和一个白蛤蜊 20; 蓝色的碗 右后 (18).", [
        (1, "蛤蜊", "白色", "球体", 0.305, 0.245, 0.050),
        (2, "蛤蜊", "棕色", "球体", 0.305, 0.120, 0.050),
        (3, "蛤蜊", "棕色", "球体", 0.305, -0.005, 0.050),
        (4, "蛤蜊", "白色", "球体", 0.305, -0.130, 0.050),
        (5, "蛤蜊", "白色", "球体", 0.305, -0.255, 0.050),
        (6, "草虾", "灰色", "圆柱体", 0.455, 0.250, 0.110),
        (7, "草虾", "灰色", "圆柱体", 0.455, 0.115, 0.070),
        (8, "草虾", "红色", "圆柱体", 0.455, -0.020, 0.070),
        (9, "扇贝", "白色", "球体", 0.455, -0.160, 0.090),
        (10, "扇贝", "橙色", "球体", 0.455, -0.295, 0.090),
        (11, "柠檬", "黄色", "楔形", 0.615, 0.200, 0.050),
        (12, "柠檬", "绿色", "楔形", 0.615, 0.080, 0.050),
        (13, "花枝", "白色", "长方体", 0.615, -0.070, 0.200),
        (14, "螃蟹", "红色", "长方体", 0.615, -0.250, 0.160),
        (15, "盒子", "白色", "长方体", 0.340, 0.590, 0.260),
        (16, "盒子", "白色", "长方体", 0.345, -0.590, 0.260),
        (17, "桶", "红色", "圆柱体", 0.790, 0.400, 0.260),
        (18, "碗", "蓝色", "圆柱体", 0.800, -0.380, 0.220),
        (19, "草虾", "灰色", "圆柱体", 0.770, 0.430, 0.070),
        (20, "蛤蜊", "白色", "球体", 0.815, 0.375, 0.050),
    ]),
}


def z_of(name, size):
    return 0.650 if name in CONTAINERS else round(0.625 + size / 2, 4)


def write():
    os.makedirs(OUT, exist_ok=True)
    for sc, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- blind set 22: %s -->" % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, size) in objs:
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z_of(n, size), size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, sc + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write()
    print("wrote", ", ".join(SCENES))
