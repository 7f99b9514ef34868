#!/usr/bin/env python3
"""Write the five blind-set-32 maps (contracts §1). Objects: z = 0.625 + size/2; containers: z = 0.650."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'tray', 'box', 'bucket', 'basket', 'bin', 'bowl', '托盘', '盒子', '桶', '篮子', '碗', '垃圾桶'}

# (id, name, color, shape, x, y, size)
SCENES = {
 'ice_counter': ("blind set 32: fishmonger's ice counter, crowded (16 loose). Front row 5 snappers red/red/pink/red/silver; "
   "row 2 flounders big brown 6 / small brown 7 / small grey 8, pink fillet 9; row 3 lemons yellow 10, yellow 11, green 12, "
   "white tub 13, silver scoop 14; back row silver sprats 15, 16. Silver tray front left (17) holding a yellow lemon 21 and a "
   "red snapper 22; white box front right (18, empty); TWO BLUE BUCKETS at the back, left (19, empty) and right (20) holding a silver sprat 23.", [
  (1, 'snapper', 'red', 'box', 0.290, 0.270, 0.120),
  (2, 'snapper', 'red', 'box', 0.290, 0.140, 0.120),
  (3, 'snapper', 'pink', 'box', 0.290, 0.010, 0.120),
  (4, 'snapper', 'red', 'box', 0.290, -0.120, 0.120),
  (5, 'snapper', 'silver', 'box', 0.290, -0.250, 0.120),
  (6, 'flounder', 'brown', 'box', 0.445, 0.240, 0.200),
  (7, 'flounder', 'brown', 'box', 0.445, 0.050, 0.130),
  (8, 'flounder', 'grey', 'box', 0.445, -0.110, 0.130),
  (9, 'fillet', 'pink', 'box', 0.445, -0.270, 0.150),
  (10, 'lemon', 'yellow', 'sphere', 0.600, 0.260, 0.070),
  (11, 'lemon', 'yellow', 'sphere', 0.600, 0.140, 0.070),
  (12, 'lemon', 'green', 'sphere', 0.600, 0.020, 0.070),
  (13, 'tub', 'white', 'cylinder', 0.600, -0.120, 0.110),
  (14, 'scoop', 'silver', 'box', 0.600, -0.270, 0.160),
  (15, 'sprat', 'silver', 'box', 0.740, 0.120, 0.060),
  (16, 'sprat', 'silver', 'box', 0.740, -0.030, 0.060),
  (17, 'tray', 'silver', 'box', 0.350, 0.515, 0.300),
  (18, 'box', 'white', 'box', 0.335, -0.530, 0.260),
  (19, 'bucket', 'blue', 'cylinder', 0.750, 0.430, 0.260),
  (20, 'bucket', 'blue', 'cylinder', 0.750, -0.420, 0.260),
  (21, 'lemon', 'yellow', 'sphere', 0.310, 0.490, 0.070),
  (22, 'snapper', 'red', 'box', 0.370, 0.560, 0.120),
  (23, 'sprat', 'silver', 'box', 0.760, -0.400, 0.060),
 ]),
 'toy_clinic': ("blind set 32: toy-repair workshop. Front row 4 wheels black/red/black/black (even: no middle wheel; middle black wheel = 3); "
   "row 2 robots big blue 5 / small blue 6 / small red 7, red kite 8; row 3 bunnies brown 9 / white 10, yellow xylophone 11, green pinwheel 12. "
   "TWO YELLOW BASKETS front left (13, holding a white bunny 17) and front right (14, empty); yellow box at the back (15, empty); "
   "grey bin back left (16) holding a small red robot 18 and a black wheel 19.", [
  (1, 'wheel', 'black', 'cylinder', 0.300, 0.240, 0.080),
  (2, 'wheel', 'red', 'cylinder', 0.300, 0.090, 0.080),
  (3, 'wheel', 'black', 'cylinder', 0.300, -0.060, 0.080),
  (4, 'wheel', 'black', 'cylinder', 0.300, -0.210, 0.080),
  (5, 'robot', 'blue', 'box', 0.450, 0.260, 0.180),
  (6, 'robot', 'blue', 'box', 0.450, 0.080, 0.110),
  (7, 'robot', 'red', 'box', 0.450, -0.070, 0.110),
  (8, 'kite', 'red', 'box', 0.450, -0.250, 0.200),
  (9, 'bunny', 'brown', 'box', 0.610, 0.250, 0.140),
  (10, 'bunny', 'white', 'box', 0.610, 0.100, 0.140),
  (11, 'xylophone', 'yellow', 'box', 0.610, -0.080, 0.240),
  (12, 'pinwheel', 'green', 'cylinder', 0.610, -0.260, 0.130),
  (13, 'basket', 'yellow', 'box', 0.380, 0.530, 0.280),
  (14, 'basket', 'yellow', 'box', 0.380, -0.530, 0.280),
  (15, 'box', 'yellow', 'box', 0.790, 0.000, 0.260),
  (16, 'bin', 'grey', 'cylinder', 0.760, 0.430, 0.260),
  (17, 'bunny', 'white', 'box', 0.370, 0.540, 0.140),
  (18, 'robot', 'red', 'box', 0.740, 0.410, 0.110),
  (19, 'wheel', 'black', 'cylinder', 0.790, 0.460, 0.080),
 ]),
 'bike_bench': ("blind set 32: bicycle workshop bench. Front row 5 reflectors red/orange/orange/red/white; row 2 spanners big silver 6 / "
   "small silver 7 / small red 8, black tyre 9; row 3 bells blue 10 / silver 11, an orange (fruit) 12, black patch 13, silver pump 14. "
   "TWO BLACK BOXES: front right (15) and back left (16, holding a red reflector 18); red bucket back right (17) holding a silver bell 19 and a black patch 20.", [
  (1, 'reflector', 'red', 'box', 0.285, 0.280, 0.060),
  (2, 'reflector', 'orange', 'box', 0.285, 0.150, 0.060),
  (3, 'reflector', 'orange', 'box', 0.285, 0.020, 0.060),
  (4, 'reflector', 'red', 'box', 0.285, -0.110, 0.060),
  (5, 'reflector', 'white', 'box', 0.285, -0.240, 0.060),
  (6, 'spanner', 'silver', 'box', 0.440, 0.240, 0.220),
  (7, 'spanner', 'silver', 'box', 0.440, 0.050, 0.140),
  (8, 'spanner', 'red', 'box', 0.440, -0.100, 0.140),
  (9, 'tyre', 'black', 'cylinder', 0.440, -0.310, 0.220),
  (10, 'bell', 'blue', 'cylinder', 0.610, 0.250, 0.070),
  (11, 'bell', 'silver', 'cylinder', 0.610, 0.130, 0.070),
  (12, 'orange', 'orange', 'sphere', 0.610, 0.010, 0.080),
  (13, 'patch', 'black', 'box', 0.610, -0.110, 0.060),
  (14, 'pump', 'silver', 'cylinder', 0.640, -0.250, 0.220),
  (15, 'box', 'black', 'box', 0.345, -0.545, 0.260),
  (16, 'box', 'black', 'box', 0.760, 0.420, 0.260),
  (17, 'bucket', 'red', 'cylinder', 0.770, -0.460, 0.260),
  (18, 'reflector', 'red', 'box', 0.740, 0.400, 0.060),
  (19, 'bell', 'silver', 'cylinder', 0.750, -0.440, 0.070),
  (20, 'patch', 'black', 'box', 0.800, -0.490, 0.060),
 ]),
 'zh_chabao': ("blind set 32 (zh values): tea-shop packing table. 前排 5 茶包 粉/粉/蓝/粉/蓝; 第二排 茶砖 大棕 6 / 小棕 7 / 小黑 8, 红封口夹 9; "
   "第三排 茶勺 绿 10 / 黄 11, 白干燥剂 12, 13, 红标签 14. TWO WHITE BOXES: 左前 (15) and 右后 (17); 棕篮子 右前 (16) holding a 粉茶包 19; "
   "红托盘 左后 (18) holding a 白干燥剂 20 and a 绿茶勺 21.", [
  (1, '茶包', '粉色', 'box', 0.290, 0.260, 0.060),
  (2, '茶包', '粉色', 'box', 0.290, 0.130, 0.060),
  (3, '茶包', '蓝色', 'box', 0.290, 0.000, 0.060),
  (4, '茶包', '粉色', 'box', 0.290, -0.130, 0.060),
  (5, '茶包', '蓝色', 'box', 0.290, -0.260, 0.060),
  (6, '茶砖', '棕色', 'box', 0.440, 0.240, 0.200),
  (7, '茶砖', '棕色', 'box', 0.440, 0.050, 0.130),
  (8, '茶砖', '黑色', 'box', 0.440, -0.110, 0.130),
  (9, '封口夹', '红色', 'box', 0.440, -0.260, 0.070),
  (10, '茶勺', '绿色', 'box', 0.600, 0.250, 0.150),
  (11, '茶勺', '黄色', 'box', 0.600, 0.090, 0.150),
  (12, '干燥剂', '白色', 'box', 0.600, -0.040, 0.050),
  (13, '干燥剂', '白色', 'box', 0.600, -0.150, 0.050),
  (14, '标签', '红色', 'box', 0.600, -0.270, 0.060),
  (15, '盒子', '白色', 'box', 0.350, 0.510, 0.260),
  (16, '篮子', '棕色', 'box', 0.340, -0.520, 0.280),
  (17, '盒子', '白色', 'box', 0.760, -0.420, 0.260),
  (18, '托盘', '红色', 'box', 0.770, 0.410, 0.300),
  (19, '茶包', '粉色', 'box', 0.330, -0.500, 0.060),
  (20, '干燥剂', '白色', 'box', 0.740, 0.400, 0.050),
  (21, '茶勺', '绿色', 'box', 0.790, 0.450, 0.150),
 ]),
 'zh_bingtai': ("blind set 32 (zh values): fish stall ice counter. 前排 4 鲫鱼 银/灰/银/银 (even; middle 银鲫鱼 = 3); 第二排 鱿鱼 大粉 5 / 小粉 6 / "
   "小白 7, 银冰铲 8; 第三排 柠檬 黄 9 / 黄 10 / 绿 11, 红刮鳞器 12, 蓝冰袋 13. TWO BLUE BUCKETS 左前 (14, holding a 灰鲫鱼 18 and a 黄柠檬 19) "
   "and 右前 (15, empty); 白托盘 at the back (16, empty); 黄篮子 左后 (17) holding a 小白鱿鱼 20.", [
  (1, '鲫鱼', '银色', 'box', 0.300, 0.240, 0.140),
  (2, '鲫鱼', '灰色', 'box', 0.300, 0.090, 0.140),
  (3, '鲫鱼', '银色', 'box', 0.300, -0.060, 0.140),
  (4, '鲫鱼', '银色', 'box', 0.300, -0.210, 0.140),
  (5, '鱿鱼', '粉色', 'box', 0.465, 0.250, 0.220),
  (6, '鱿鱼', '粉色', 'box', 0.465, 0.060, 0.140),
  (7, '鱿鱼', '白色', 'box', 0.465, -0.100, 0.140),
  (8, '冰铲', '银色', 'box', 0.465, -0.270, 0.180),
  (9, '柠檬', '黄色', 'sphere', 0.615, 0.250, 0.070),
  (10, '柠檬', '黄色', 'sphere', 0.615, 0.130, 0.070),
  (11, '柠檬', '绿色', 'sphere', 0.615, 0.010, 0.070),
  (12, '刮鳞器', '红色', 'box', 0.615, -0.120, 0.120),
  (13, '冰袋', '蓝色', 'box', 0.615, -0.260, 0.100),
  (14, '桶', '蓝色', 'cylinder', 0.340, 0.520, 0.260),
  (15, '桶', '蓝色', 'cylinder', 0.340, -0.530, 0.260),
  (16, '托盘', '白色', 'box', 0.790, -0.040, 0.300),
  (17, '篮子', '黄色', 'box', 0.760, 0.450, 0.280),
  (18, '鲫鱼', '灰色', 'box', 0.320, 0.500, 0.140),
  (19, '柠檬', '黄色', 'sphere', 0.370, 0.560, 0.070),
  (20, '鱿鱼', '白色', 'box', 0.770, 0.440, 0.140),
 ]),
}


def z_of(name, size):
    return 0.650 if name in CONTAINERS else 0.625 + size / 2


def main():
    os.makedirs(OUT, exist_ok=True)
    for scene, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', '<!-- %s -->' % comment, '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, s) in objs:
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, sh, x, y, z_of(n, s), s))
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, scene + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')
    print('wrote', len(SCENES), 'scenes')


if __name__ == '__main__':
    main()
