#!/usr/bin/env python3
"""Write the five maps of blind set 35 (objects at z = 0.625 + size/2, containers at z = 0.650)."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"tray", "box", "bin", "bucket", "basket", "bowl", "托盘", "盒子", "垃圾桶", "桶", "篮子", "碗"}

# id, name, color, shape, x, y, size
SCENES = {
 "desk_tidy": ("office desk being tidied. Front row 5 thumbtacks red/blue/red/red/yellow; row 2 styluses black/yellow (long), paperweights big green 8 / small green 9 / small white 10; back row yellow folder, brown coaster, black coaster, black dongle. TWO GREY TRAYS front left (15) and front right (16); blue box back left (17) holding a red thumbtack 19 and a small white paperweight 20; black bin back right (18) holding a green folder 21.", [
  (1, "thumbtack", "red", "cylinder", 0.300, 0.240, 0.025),
  (2, "thumbtack", "blue", "cylinder", 0.300, 0.120, 0.025),
  (3, "thumbtack", "red", "cylinder", 0.300, 0.000, 0.025),
  (4, "thumbtack", "red", "cylinder", 0.300, -0.120, 0.025),
  (5, "thumbtack", "yellow", "cylinder", 0.300, -0.240, 0.025),
  (6, "stylus", "black", "cylinder", 0.450, 0.260, 0.140),
  (7, "stylus", "yellow", "cylinder", 0.450, 0.110, 0.140),
  (8, "paperweight", "green", "sphere", 0.450, -0.040, 0.090),
  (9, "paperweight", "green", "sphere", 0.450, -0.170, 0.060),
  (10, "paperweight", "white", "sphere", 0.450, -0.300, 0.060),
  (11, "folder", "yellow", "box", 0.610, 0.220, 0.160),
  (12, "coaster", "brown", "cylinder", 0.610, -0.020, 0.090),
  (13, "coaster", "black", "cylinder", 0.610, -0.150, 0.090),
  (14, "dongle", "black", "box", 0.610, -0.290, 0.050),
  (15, "tray", "grey", "box", 0.340, 0.500, 0.240),
  (16, "tray", "grey", "box", 0.340, -0.500, 0.240),
  (17, "box", "blue", "box", 0.765, 0.435, 0.220),
  (18, "bin", "black", "cylinder", 0.770, -0.430, 0.220),
  (19, "thumbtack", "red", "cylinder", 0.740, 0.400, 0.025),
  (20, "paperweight", "white", "sphere", 0.800, 0.460, 0.060),
  (21, "folder", "green", "box", 0.775, -0.425, 0.160),
 ]),
 "kids_art": ("children's art table, crowded front row of 6 beads red/yellow/red/blue/yellow/red (even, one size); row 2 playdough big red 7 / small red 8 / small blue 9, black inkpad, black charcoal; back row straws purple/yellow (long), red tassel. TWO GREEN TRAYS on the right, front (15) and back (16); yellow bucket front left (17) holding an orange straw 21; red box back left (18) holding a blue bead 19 and a small red playdough 20.", [
  (1, "bead", "red", "sphere", 0.290, 0.250, 0.030),
  (2, "bead", "yellow", "sphere", 0.290, 0.150, 0.030),
  (3, "bead", "red", "sphere", 0.290, 0.050, 0.030),
  (4, "bead", "blue", "sphere", 0.290, -0.050, 0.030),
  (5, "bead", "yellow", "sphere", 0.290, -0.150, 0.030),
  (6, "bead", "red", "sphere", 0.290, -0.250, 0.030),
  (7, "playdough", "red", "cylinder", 0.440, 0.250, 0.100),
  (8, "playdough", "red", "cylinder", 0.440, 0.110, 0.070),
  (9, "playdough", "blue", "cylinder", 0.440, -0.020, 0.070),
  (10, "inkpad", "black", "box", 0.440, -0.170, 0.100),
  (11, "charcoal", "black", "box", 0.440, -0.310, 0.080),
  (12, "straw", "purple", "cylinder", 0.600, 0.180, 0.140),
  (13, "straw", "yellow", "cylinder", 0.600, -0.010, 0.140),
  (14, "tassel", "red", "box", 0.600, -0.180, 0.090),
  (15, "tray", "green", "box", 0.360, -0.500, 0.240),
  (16, "tray", "green", "box", 0.760, -0.460, 0.240),
  (17, "bucket", "yellow", "cylinder", 0.360, 0.500, 0.220),
  (18, "box", "red", "box", 0.760, 0.440, 0.220),
  (19, "bead", "blue", "sphere", 0.730, 0.410, 0.030),
  (20, "playdough", "red", "cylinder", 0.790, 0.470, 0.070),
  (21, "straw", "orange", "cylinder", 0.360, 0.500, 0.140),
 ]),
 "dog_groom": ("dog-grooming table. Front row 4 treats brown/white/brown/brown (even, one size); row 2 slickers big blue 5 / small blue 6 / small pink 7, silver clipper; back row squeakers yellow/pink (round), red bandana, black muzzle. TWO BROWN BASKETS diagonal: front left (13) and back right (14, holding a yellow squeaker 19); white bowl front right (15) holding a brown treat 17 and a white treat 18; blue bucket back left (16).", [
  (1, "treat", "brown", "box", 0.300, 0.210, 0.050),
  (2, "treat", "white", "box", 0.300, 0.070, 0.050),
  (3, "treat", "brown", "box", 0.300, -0.070, 0.050),
  (4, "treat", "brown", "box", 0.300, -0.210, 0.050),
  (5, "slicker", "blue", "box", 0.450, 0.250, 0.150),
  (6, "slicker", "blue", "box", 0.450, 0.090, 0.100),
  (7, "slicker", "pink", "box", 0.450, -0.060, 0.100),
  (8, "clipper", "silver", "box", 0.450, -0.220, 0.140),
  (9, "squeaker", "yellow", "sphere", 0.610, 0.200, 0.070),
  (10, "squeaker", "pink", "sphere", 0.610, -0.010, 0.070),
  (11, "bandana", "red", "box", 0.610, -0.140, 0.160),
  (12, "muzzle", "black", "box", 0.610, -0.290, 0.120),
  (13, "basket", "brown", "box", 0.340, 0.500, 0.220),
  (14, "basket", "brown", "box", 0.780, -0.470, 0.220),
  (15, "bowl", "white", "cylinder", 0.340, -0.500, 0.200),
  (16, "bucket", "blue", "cylinder", 0.780, 0.440, 0.200),
  (17, "treat", "brown", "box", 0.310, -0.470, 0.050),
  (18, "treat", "white", "box", 0.370, -0.530, 0.050),
  (19, "squeaker", "yellow", "sphere", 0.780, -0.470, 0.070),
 ]),
 "zh_yushi": ("浴室置物架 (Chinese values). Front row 5 发圈 黑/黑/粉/黑/白 (one size); row 2 洗发水 大蓝 6 / 小蓝 7 / 小白 8, 润唇膏 红/粉; back row 浴球 大粉 11 / 小粉 12 / 小黄 13 (round), 黑梳子 (long). TWO BLUE 篮子 on the left, front (15) and back (16, holding a 黑发圈 19 and a 绿面膜 20); 粉盒子 front right (17) holding a 红润唇膏 21; 白桶 back right (18).", [
  (1, "发圈", "黑色", "圆柱体", 0.300, 0.260, 0.040),
  (2, "发圈", "黑色", "圆柱体", 0.300, 0.130, 0.040),
  (3, "发圈", "粉色", "圆柱体", 0.300, 0.000, 0.040),
  (4, "发圈", "黑色", "圆柱体", 0.300, -0.130, 0.040),
  (5, "发圈", "白色", "圆柱体", 0.300, -0.260, 0.040),
  (6, "洗发水", "蓝色", "圆柱体", 0.450, 0.250, 0.200),
  (7, "洗发水", "蓝色", "圆柱体", 0.450, 0.070, 0.140),
  (8, "洗发水", "白色", "圆柱体", 0.450, -0.090, 0.140),
  (9, "润唇膏", "红色", "圆柱体", 0.450, -0.220, 0.060),
  (10, "润唇膏", "粉色", "圆柱体", 0.450, -0.320, 0.060),
  (11, "浴球", "粉色", "球体", 0.610, 0.200, 0.090),
  (12, "浴球", "粉色", "球体", 0.610, -0.010, 0.060),
  (13, "浴球", "黄色", "球体", 0.610, -0.120, 0.060),
  (14, "梳子", "黑色", "长方体", 0.610, -0.280, 0.160),
  (15, "篮子", "蓝色", "长方体", 0.340, 0.500, 0.220),
  (16, "篮子", "蓝色", "长方体", 0.770, 0.440, 0.220),
  (17, "盒子", "粉色", "长方体", 0.340, -0.500, 0.220),
  (18, "桶", "白色", "圆柱体", 0.780, -0.460, 0.200),
  (19, "发圈", "黑色", "圆柱体", 0.740, 0.410, 0.040),
  (20, "面膜", "绿色", "长方体", 0.800, 0.470, 0.080),
  (21, "润唇膏", "红色", "圆柱体", 0.340, -0.500, 0.060),
 ]),
 "zh_meirong": ("宠物美容台 (Chinese values). Crowded front row of 6, 肉干 and 领结 alternating: 肉干 棕 1 / 领结 红 2 / 肉干 棕 3 / 领结 蓝 4 / 肉干 棕 5 / 领结 红 6; row 2 针梳 大蓝 7 / 小蓝 8 / 小绿 9, 银指甲剪, 白洗耳液; back row 红牵引绳 (long), 嘴套 黑/绿, 黄洗耳液. 绿碗 front left (18) holding a 棕肉干 20 and a 蓝领结 21; 红盒子 front right (19); TWO GREY 托盘 at the back, left (16) and right (17, holding a 银指甲剪 22).", [
  (1, "肉干", "棕色", "长方体", 0.290, 0.270, 0.050),
  (2, "领结", "红色", "长方体", 0.290, 0.160, 0.060),
  (3, "肉干", "棕色", "长方体", 0.290, 0.040, 0.050),
  (4, "领结", "蓝色", "长方体", 0.290, -0.070, 0.060),
  (5, "肉干", "棕色", "长方体", 0.290, -0.180, 0.050),
  (6, "领结", "红色", "长方体", 0.290, -0.290, 0.060),
  (7, "针梳", "蓝色", "长方体", 0.450, 0.240, 0.150),
  (8, "针梳", "蓝色", "长方体", 0.450, 0.090, 0.100),
  (9, "针梳", "绿色", "长方体", 0.450, -0.050, 0.100),
  (10, "指甲剪", "银色", "长方体", 0.450, -0.190, 0.090),
  (11, "洗耳液", "白色", "圆柱体", 0.450, -0.320, 0.090),
  (12, "牵引绳", "红色", "长方体", 0.620, 0.190, 0.180),
  (13, "嘴套", "黑色", "长方体", 0.620, -0.020, 0.110),
  (14, "嘴套", "绿色", "长方体", 0.620, -0.160, 0.110),
  (15, "洗耳液", "黄色", "圆柱体", 0.620, -0.300, 0.090),
  (16, "托盘", "灰色", "长方体", 0.775, 0.440, 0.220),
  (17, "托盘", "灰色", "长方体", 0.775, -0.440, 0.220),
  (18, "碗", "绿色", "圆柱体", 0.330, 0.510, 0.200),
  (19, "盒子", "红色", "长方体", 0.340, -0.510, 0.220),
  (20, "肉干", "棕色", "长方体", 0.320, 0.490, 0.050),
  (21, "领结", "蓝色", "长方体", 0.360, 0.550, 0.060),
  (22, "指甲剪", "银色", "长方体", 0.775, -0.440, 0.090),
 ]),
}

def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (note, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- blind set 35: %s -->" % note,
                 '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, s) in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + s / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, sh, x, y, z, s))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        print("wrote", name)

if __name__ == "__main__":
    write()
