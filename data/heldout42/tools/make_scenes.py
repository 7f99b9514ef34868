#!/usr/bin/env python3
"""Writes the five maps of blind set 42 (contracts §1). Objects at z = 0.625 + size/2,
containers at z = 0.650."""
import os

CONTAINERS = {"box", "basket", "tray", "bin", "bowl", "bucket",
              "盒子", "篮子", "托盘", "垃圾桶", "碗", "桶"}

# (id, name, color, shape, x, y, size)
SCENES = {
 "gift_counter": ("blind set 42: museum gift-shop counter, crowded (16 loose). Front row 5 keychains "
   "red/silver/blue/red/red; row 2 snowglobes big white 6 / small white 7 / small blue 8, badges blue 9 / red 10; "
   "row 3 postcards blue 11 / green 12, red bookmark 13, grey statuette 14; back row medallions yellow 15 / silver 16. "
   "TWO WHITE BOXES on the left at the same y, front (17) and back (18, holding a blue bookmark 24); "
   "brown basket front right (19) holding a red keychain 21 and a blue postcard 22; black tray back right (20) "
   "holding a blue badge 23.", [
  (1, "keychain", "red", "box", 0.290, 0.270, 0.070),
  (2, "keychain", "silver", "box", 0.290, 0.140, 0.070),
  (3, "keychain", "blue", "box", 0.290, 0.010, 0.070),
  (4, "keychain", "red", "box", 0.290, -0.120, 0.070),
  (5, "keychain", "red", "box", 0.290, -0.250, 0.070),
  (6, "snowglobe", "white", "sphere", 0.440, 0.250, 0.120),
  (7, "snowglobe", "white", "sphere", 0.440, 0.110, 0.080),
  (8, "snowglobe", "blue", "sphere", 0.440, -0.030, 0.080),
  (9, "badge", "blue", "cylinder", 0.440, -0.170, 0.050),
  (10, "badge", "red", "cylinder", 0.440, -0.290, 0.050),
  (11, "postcard", "blue", "box", 0.590, 0.230, 0.150),
  (12, "postcard", "green", "box", 0.590, 0.060, 0.150),
  (13, "bookmark", "red", "box", 0.590, -0.100, 0.160),
  (14, "statuette", "grey", "cylinder", 0.590, -0.270, 0.200),
  (15, "medallion", "yellow", "cylinder", 0.730, 0.080, 0.060),
  (16, "medallion", "silver", "cylinder", 0.730, -0.060, 0.060),
  (17, "box", "white", "box", 0.330, 0.540, 0.220),
  (18, "box", "white", "box", 0.760, 0.540, 0.220),
  (19, "basket", "brown", "box", 0.340, -0.550, 0.260),
  (20, "tray", "black", "box", 0.780, -0.480, 0.300),
  (21, "keychain", "red", "box", 0.320, -0.570, 0.070),
  (22, "postcard", "blue", "box", 0.370, -0.520, 0.150),
  (23, "badge", "blue", "cylinder", 0.790, -0.460, 0.050),
  (24, "bookmark", "blue", "box", 0.770, 0.530, 0.160),
 ]),
 "vet_table": ("blind set 42: veterinary clinic table. Front row 4 tablets pink/white/pink/pink (even); "
   "row 2 catheters big yellow 5 / small yellow 6 / small purple 7, black otoscope 8; row 3 biscuits brown 9, 10 / "
   "orange 11, grey scanner 12; back green suture 13. TWO GREY BOWLS at the front, left (14, holding a brown biscuit 18) "
   "and right (15, empty); white tray back right (16) holding a white tablet 19 and a small purple catheter 20; "
   "yellow bin back left (17, empty).", [
  (1, "tablet", "pink", "cylinder", 0.300, 0.250, 0.030),
  (2, "tablet", "white", "cylinder", 0.300, 0.110, 0.030),
  (3, "tablet", "pink", "cylinder", 0.300, -0.040, 0.030),
  (4, "tablet", "pink", "cylinder", 0.300, -0.190, 0.030),
  (5, "catheter", "yellow", "cylinder", 0.450, 0.260, 0.180),
  (6, "catheter", "yellow", "cylinder", 0.450, 0.090, 0.110),
  (7, "catheter", "purple", "cylinder", 0.450, -0.070, 0.110),
  (8, "otoscope", "black", "cylinder", 0.450, -0.230, 0.160),
  (9, "biscuit", "brown", "box", 0.600, 0.200, 0.060),
  (10, "biscuit", "brown", "box", 0.600, 0.060, 0.060),
  (11, "biscuit", "orange", "box", 0.600, -0.080, 0.060),
  (12, "scanner", "grey", "box", 0.600, -0.240, 0.170),
  (13, "suture", "green", "box", 0.740, 0.050, 0.060),
  (14, "bowl", "grey", "cylinder", 0.345, 0.568, 0.200),
  (15, "bowl", "grey", "cylinder", 0.345, -0.568, 0.200),
  (16, "tray", "white", "box", 0.760, -0.470, 0.300),
  (17, "bin", "yellow", "cylinder", 0.788, 0.456, 0.240),
  (18, "biscuit", "brown", "box", 0.350, 0.540, 0.060),
  (19, "tablet", "white", "cylinder", 0.740, -0.450, 0.030),
  (20, "catheter", "purple", "cylinder", 0.790, -0.500, 0.110),
 ]),
 "campsite_gear": ("blind set 42: camping-gear table. Front row 5 matchboxes red/yellow/red/green/yellow; row 2 "
   "stoves big silver 6 / small silver 7 / small green 8, red multitool 9; row 3 grey flints 10, 11, orange poncho 12, "
   "black firesteel 13; back blue gaiter 14. TWO GREEN BUCKETS on the right at the same y, front (15) and back "
   "(16, holding a green matchbox 21); brown basket on the left (17) holding a red matchbox 19 and a grey flint 20; "
   "black bin back left (18, empty).", [
  (1, "matchbox", "red", "box", 0.280, 0.262, 0.060),
  (2, "matchbox", "yellow", "box", 0.280, 0.131, 0.060),
  (3, "matchbox", "red", "box", 0.280, 0.004, 0.060),
  (4, "matchbox", "green", "box", 0.280, -0.123, 0.060),
  (5, "matchbox", "yellow", "box", 0.280, -0.251, 0.060),
  (6, "stove", "silver", "cylinder", 0.430, 0.230, 0.200),
  (7, "stove", "silver", "cylinder", 0.430, 0.040, 0.130),
  (8, "stove", "green", "cylinder", 0.430, -0.120, 0.130),
  (9, "multitool", "red", "box", 0.430, -0.270, 0.100),
  (10, "flint", "grey", "box", 0.600, 0.190, 0.050),
  (11, "flint", "grey", "box", 0.600, 0.060, 0.050),
  (12, "poncho", "orange", "box", 0.600, -0.100, 0.220),
  (13, "firesteel", "black", "cylinder", 0.600, -0.290, 0.120),
  (14, "gaiter", "blue", "box", 0.740, 0.000, 0.180),
  (15, "bucket", "green", "cylinder", 0.325, -0.545, 0.240),
  (16, "bucket", "green", "cylinder", 0.735, -0.545, 0.240),
  (17, "basket", "brown", "box", 0.420, 0.560, 0.260),
  (18, "bin", "black", "cylinder", 0.790, 0.420, 0.220),
  (19, "matchbox", "red", "box", 0.400, 0.540, 0.060),
  (20, "flint", "grey", "box", 0.450, 0.590, 0.050),
  (21, "matchbox", "green", "box", 0.740, -0.560, 0.060),
 ]),
 "zh_chaxi_tuopan": ("blind set 42: 茶席 (Chinese values). Front row 5 茶杯 白/白/绿/白/红; row 2 茶针 黑 6 / 棕 7, 银茶漏 8, "
   "蓝茶巾 9; row 3 茶罐 大绿 10 / 小绿 11 / 小黑 12; back 白茶巾 13. 黑托盘 front left (14) holding a 白茶杯 18 and a "
   "绿茶杯 19; TWO WHITE 碗 on the right at the same y, front (15, empty) and back (16, holding a 黑茶针 20); "
   "棕盒子 back left (17, empty).", [
  (1, "茶杯", "白色", "圆柱体", 0.300, 0.236, 0.050),
  (2, "茶杯", "白色", "圆柱体", 0.300, 0.118, 0.050),
  (3, "茶杯", "绿色", "圆柱体", 0.300, 0.002, 0.050),
  (4, "茶杯", "白色", "圆柱体", 0.300, -0.116, 0.050),
  (5, "茶杯", "红色", "圆柱体", 0.300, -0.234, 0.050),
  (6, "茶针", "黑色", "圆柱体", 0.450, 0.220, 0.140),
  (7, "茶针", "棕色", "圆柱体", 0.450, 0.080, 0.140),
  (8, "茶漏", "银色", "圆柱体", 0.450, -0.060, 0.080),
  (9, "茶巾", "蓝色", "长方体", 0.450, -0.230, 0.200),
  (10, "茶罐", "绿色", "圆柱体", 0.600, 0.180, 0.150),
  (11, "茶罐", "绿色", "圆柱体", 0.600, 0.030, 0.100),
  (12, "茶罐", "黑色", "圆柱体", 0.600, -0.120, 0.100),
  (13, "茶巾", "白色", "长方体", 0.740, -0.050, 0.200),
  (14, "托盘", "黑色", "长方体", 0.353, 0.572, 0.260),
  (15, "碗", "白色", "圆柱体", 0.324, -0.546, 0.200),
  (16, "碗", "白色", "圆柱体", 0.750, -0.546, 0.200),
  (17, "盒子", "棕色", "长方体", 0.770, 0.450, 0.240),
  (18, "茶杯", "白色", "圆柱体", 0.330, 0.540, 0.050),
  (19, "茶杯", "绿色", "圆柱体", 0.360, 0.590, 0.050),
  (20, "茶针", "黑色", "圆柱体", 0.740, -0.530, 0.140),
 ]),
 "zh_wenchuang": ("blind set 42: 博物馆文创柜台 (Chinese values). Front row 书签 红/黄/红/红 + 黄纪念币 5; row 2 扇子 "
   "大红 6 / 小红 7 / 小白 8; row 3 钥匙扣 蓝 9 / 蓝 10 / 黄 11, 红徽章 12, 白明信片 13; back 绿明信片 14. TWO RED 盒子 on "
   "the left at the same y, front (15, empty) and back (16, holding a 蓝钥匙扣 19); 黄篮子 front right (17) holding a "
   "红书签 20 and a 黄纪念币 21; 白托盘 back right (18, empty).", [
  (1, "书签", "红色", "长方体", 0.290, 0.255, 0.120),
  (2, "书签", "黄色", "长方体", 0.290, 0.125, 0.120),
  (3, "书签", "红色", "长方体", 0.290, -0.005, 0.120),
  (4, "书签", "红色", "长方体", 0.290, -0.135, 0.120),
  (5, "纪念币", "黄色", "圆柱体", 0.290, -0.265, 0.040),
  (6, "扇子", "红色", "长方体", 0.440, 0.200, 0.240),
  (7, "扇子", "红色", "长方体", 0.440, 0.000, 0.160),
  (8, "扇子", "白色", "长方体", 0.440, -0.170, 0.160),
  (9, "钥匙扣", "蓝色", "长方体", 0.600, 0.220, 0.070),
  (10, "钥匙扣", "蓝色", "长方体", 0.600, 0.090, 0.070),
  (11, "钥匙扣", "黄色", "长方体", 0.600, -0.040, 0.070),
  (12, "徽章", "红色", "圆柱体", 0.600, -0.170, 0.050),
  (13, "明信片", "白色", "长方体", 0.600, -0.310, 0.150),
  (14, "明信片", "绿色", "长方体", 0.740, 0.030, 0.150),
  (15, "盒子", "红色", "长方体", 0.342, 0.571, 0.220),
  (16, "盒子", "红色", "长方体", 0.760, 0.571, 0.220),
  (17, "篮子", "黄色", "长方体", 0.350, -0.560, 0.260),
  (18, "托盘", "白色", "长方体", 0.780, -0.500, 0.300),
  (19, "钥匙扣", "蓝色", "长方体", 0.750, 0.550, 0.070),
  (20, "书签", "红色", "长方体", 0.340, -0.540, 0.120),
  (21, "纪念币", "黄色", "圆柱体", 0.370, -0.590, 0.040),
 ]),
}


def main():
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
    os.makedirs(here, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->",
                 '<semantic_map frame="robot">']
        for i, n, c, s, x, y, size in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + size / 2
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" x="{x:.3f}" y="{y:.3f}" '
                         f'z="{z:.4f}" size="{size:.3f}"/>')
        lines.append("</semantic_map>")
        with open(os.path.join(here, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
        print("wrote", name)


if __name__ == "__main__":
    main()
