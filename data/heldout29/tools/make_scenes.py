"""Write the five blind-set-29 semantic maps (contracts §1).

Loose objects sit at z = 0.625 + size/2, containers at z = 0.650.
Rows: objects of one row share x.  Containers flagged with C.
"""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')

C = 'C'  # container marker

# (id, name, color, shape, x, y, size[, C])
SCENES = {
 'dental_tray': ("dental clinic instrument tray (en). Front row 5 cartridges red/red/blue/red/yellow; "
  "row 2 cups big white 6 / small white 7 / small blue 8, silver scalers 9, 10; row 3 silver mirrors 11, 12, 13, blue bib 14; "
  "row 4 wedges green 15 / yellow 16. TWO WHITE TRAYS at the back, left (17, holding a mirror 22) and right (18, empty); "
  "silver bowl (kidney dish) front left (19, holding a blue cartridge 21); blue box front right (20).", [
  (1, 'cartridge', 'red', 'cylinder', 0.290, 0.270, 0.050),
  (2, 'cartridge', 'red', 'cylinder', 0.290, 0.145, 0.050),
  (3, 'cartridge', 'blue', 'cylinder', 0.290, 0.015, 0.050),
  (4, 'cartridge', 'red', 'cylinder', 0.290, -0.110, 0.050),
  (5, 'cartridge', 'yellow', 'cylinder', 0.290, -0.240, 0.050),
  (6, 'cup', 'white', 'cylinder', 0.440, 0.240, 0.110),
  (7, 'cup', 'white', 'cylinder', 0.440, 0.100, 0.070),
  (8, 'cup', 'blue', 'cylinder', 0.440, -0.040, 0.070),
  (9, 'scaler', 'silver', 'box', 0.440, -0.190, 0.150),
  (10, 'scaler', 'silver', 'box', 0.440, -0.330, 0.150),
  (11, 'mirror', 'silver', 'cylinder', 0.590, 0.200, 0.120),
  (12, 'mirror', 'silver', 'cylinder', 0.590, 0.060, 0.120),
  (13, 'mirror', 'silver', 'cylinder', 0.590, -0.080, 0.120),
  (14, 'bib', 'blue', 'box', 0.590, -0.240, 0.200),
  (15, 'wedge', 'green', 'box', 0.720, 0.080, 0.030),
  (16, 'wedge', 'yellow', 'box', 0.720, -0.060, 0.030),
  (17, 'tray', 'white', 'box', 0.780, 0.430, 0.280, C),
  (18, 'tray', 'white', 'box', 0.780, -0.460, 0.280, C),
  (19, 'bowl', 'silver', 'cylinder', 0.340, 0.520, 0.220, C),
  (20, 'box', 'blue', 'box', 0.360, -0.540, 0.240, C),
  (21, 'cartridge', 'blue', 'cylinder', 0.320, 0.500, 0.050),
  (22, 'mirror', 'silver', 'cylinder', 0.800, 0.450, 0.120),
 ]),
 'market_stall': ("farmers' market stall (en). Front row 5 radishes red/red/white/red/red (one size); "
  "row 2 beets big red 6 / small red 7 / big yellow 8 / small yellow 9, purple kohlrabi 10; row 3 plums purple 11, purple 12, "
  "red 13, yellow 14, green kohlrabi 15; row 4 white fennel 16. TWO BROWN CRATES on the right, front (17) and back (18); "
  "green basket front left (19, holding a red radish 21 and a purple plum 22); grey bucket back left (20, empty).", [
  (1, 'radish', 'red', 'sphere', 0.300, 0.270, 0.045),
  (2, 'radish', 'red', 'sphere', 0.300, 0.140, 0.045),
  (3, 'radish', 'white', 'sphere', 0.300, 0.020, 0.045),
  (4, 'radish', 'red', 'sphere', 0.300, -0.100, 0.045),
  (5, 'radish', 'red', 'sphere', 0.300, -0.230, 0.045),
  (6, 'beet', 'red', 'sphere', 0.450, 0.250, 0.100),
  (7, 'beet', 'red', 'sphere', 0.450, 0.110, 0.065),
  (8, 'beet', 'yellow', 'sphere', 0.450, -0.030, 0.100),
  (9, 'beet', 'yellow', 'sphere', 0.450, -0.170, 0.065),
  (10, 'kohlrabi', 'purple', 'sphere', 0.450, -0.320, 0.110),
  (11, 'plum', 'purple', 'sphere', 0.600, 0.210, 0.050),
  (12, 'plum', 'purple', 'sphere', 0.600, 0.070, 0.050),
  (13, 'plum', 'red', 'sphere', 0.600, -0.050, 0.050),
  (14, 'plum', 'yellow', 'sphere', 0.600, -0.180, 0.050),
  (15, 'kohlrabi', 'green', 'sphere', 0.600, -0.330, 0.110),
  (16, 'fennel', 'white', 'sphere', 0.740, 0.020, 0.140),
  (17, 'crate', 'brown', 'box', 0.360, -0.540, 0.280, C),
  (18, 'crate', 'brown', 'box', 0.760, -0.520, 0.280, C),
  (19, 'basket', 'green', 'box', 0.370, 0.540, 0.240, C),
  (20, 'bucket', 'grey', 'cylinder', 0.780, 0.450, 0.220, C),
  (21, 'radish', 'red', 'sphere', 0.350, 0.520, 0.045),
  (22, 'plum', 'purple', 'sphere', 0.400, 0.560, 0.050),
 ]),
 'play_mat': ("child's playroom floor mat (en). Front row 5 blocks red/yellow/red/blue/yellow (one size); "
  "row 2 cars big red 6 / small red 7 / small blue 8, yellow truck 9; row 3 balls big blue 10 / small red 11 / small green 12, "
  "brown teddy 13; row 4 a red block 14. TWO RED BOXES in front, big left (15) and small right (16); yellow bucket back left "
  "(17, holding a small green ball 19 and a blue block 20); blue basket back right (18, empty).", [
  (1, 'block', 'red', 'box', 0.290, 0.250, 0.050),
  (2, 'block', 'yellow', 'box', 0.290, 0.120, 0.050),
  (3, 'block', 'red', 'box', 0.290, -0.005, 0.050),
  (4, 'block', 'blue', 'box', 0.290, -0.130, 0.050),
  (5, 'block', 'yellow', 'box', 0.290, -0.260, 0.050),
  (6, 'car', 'red', 'box', 0.440, 0.240, 0.140),
  (7, 'car', 'red', 'box', 0.440, 0.090, 0.080),
  (8, 'car', 'blue', 'box', 0.440, -0.050, 0.080),
  (9, 'truck', 'yellow', 'box', 0.440, -0.230, 0.180),
  (10, 'ball', 'blue', 'sphere', 0.600, 0.220, 0.120),
  (11, 'ball', 'red', 'sphere', 0.600, 0.080, 0.070),
  (12, 'ball', 'green', 'sphere', 0.600, -0.060, 0.070),
  (13, 'teddy', 'brown', 'box', 0.600, -0.230, 0.200),
  (14, 'block', 'red', 'box', 0.740, 0.050, 0.050),
  (15, 'box', 'red', 'box', 0.380, 0.520, 0.300, C),
  (16, 'box', 'red', 'box', 0.380, -0.530, 0.200, C),
  (17, 'bucket', 'yellow', 'cylinder', 0.780, 0.400, 0.220, C),
  (18, 'basket', 'blue', 'box', 0.780, -0.420, 0.260, C),
  (19, 'ball', 'green', 'sphere', 0.770, 0.390, 0.070),
  (20, 'block', 'blue', 'box', 0.800, 0.430, 0.050),
 ]),
 'zh_shoushi': ("首饰工作台 jewellery bench (Chinese values). Front row 5 珠子 红/白/白/红/红 (one size); "
  "row 2 戒指 大金 6 / 小金 7 / 小银 8, 红钳子 9; row 3 耳环 金 10 / 银 11, 绿吊坠 12, 银镊子 13; row 4 黑钳子 14. "
  "TWO GREY 托盘 (felt) on the left, front (15) and back (16); 白碗 front right (17, holding a 红珠子 19 and a 银戒指 20); "
  "红盒子 back right (18, empty).", [
  (1, '珠子', '红色', '球体', 0.300, 0.240, 0.030),
  (2, '珠子', '白色', '球体', 0.300, 0.120, 0.030),
  (3, '珠子', '白色', '球体', 0.300, 0.000, 0.030),
  (4, '珠子', '红色', '球体', 0.300, -0.120, 0.030),
  (5, '珠子', '红色', '球体', 0.300, -0.240, 0.030),
  (6, '戒指', '金色', '圆环', 0.450, 0.220, 0.045),
  (7, '戒指', '金色', '圆环', 0.450, 0.090, 0.030),
  (8, '戒指', '银色', '圆环', 0.450, -0.040, 0.030),
  (9, '钳子', '红色', '长方体', 0.450, -0.200, 0.150),
  (10, '耳环', '金色', '圆环', 0.600, 0.200, 0.035),
  (11, '耳环', '银色', '圆环', 0.600, 0.060, 0.035),
  (12, '吊坠', '绿色', '长方体', 0.600, -0.080, 0.040),
  (13, '镊子', '银色', '长方体', 0.600, -0.230, 0.120),
  (14, '钳子', '黑色', '长方体', 0.730, 0.000, 0.150),
  (15, '托盘', '灰色', '长方体', 0.360, 0.520, 0.260, C),
  (16, '托盘', '灰色', '长方体', 0.760, 0.480, 0.260, C),
  (17, '碗', '白色', '圆柱体', 0.360, -0.520, 0.160, C),
  (18, '盒子', '红色', '长方体', 0.780, -0.450, 0.200, C),
  (19, '珠子', '红色', '球体', 0.350, -0.510, 0.030),
  (20, '戒指', '银色', '圆环', 0.380, -0.540, 0.030),
 ]),
 'zh_dizhan': ("儿童游戏地垫 playroom mat (Chinese values). Front row 4 积木 红/黄/绿/红 (one size); "
  "row 2 球 大红 5 / 小红 6 / 小蓝 7 / 大黄 8; row 3 汽车 大蓝 9 / 小蓝 10 / 小红 11, 棕小熊 12; row 4 黄拨浪鼓 13, 蓝积木 14. "
  "TWO BLUE 箱子 in front, left (15) and right (16); 黄篮子 back left (17, holding a small green 球 19 and a 红积木 20); "
  "红桶 back right (18, empty).", [
  (1, '积木', '红色', '长方体', 0.300, 0.240, 0.050),
  (2, '积木', '黄色', '长方体', 0.300, 0.080, 0.050),
  (3, '积木', '绿色', '长方体', 0.300, -0.080, 0.050),
  (4, '积木', '红色', '长方体', 0.300, -0.240, 0.050),
  (5, '球', '红色', '球体', 0.450, 0.230, 0.120),
  (6, '球', '红色', '球体', 0.450, 0.080, 0.070),
  (7, '球', '蓝色', '球体', 0.450, -0.060, 0.070),
  (8, '球', '黄色', '球体', 0.450, -0.220, 0.120),
  (9, '汽车', '蓝色', '长方体', 0.600, 0.200, 0.150),
  (10, '汽车', '蓝色', '长方体', 0.600, 0.050, 0.090),
  (11, '汽车', '红色', '长方体', 0.600, -0.100, 0.090),
  (12, '小熊', '棕色', '长方体', 0.600, -0.260, 0.180),
  (13, '拨浪鼓', '黄色', '圆柱体', 0.740, 0.100, 0.130),
  (14, '积木', '蓝色', '长方体', 0.740, -0.060, 0.050),
  (15, '箱子', '蓝色', '长方体', 0.360, 0.530, 0.300, C),
  (16, '箱子', '蓝色', '长方体', 0.360, -0.530, 0.300, C),
  (17, '篮子', '黄色', '长方体', 0.780, 0.420, 0.240, C),
  (18, '桶', '红色', '圆柱体', 0.780, -0.420, 0.200, C),
  (19, '球', '绿色', '球体', 0.770, 0.410, 0.070),
  (20, '积木', '红色', '长方体', 0.800, 0.440, 0.050),
 ]),
}


def is_container(row):
    return len(row) > 7 and row[7] == C


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, rows) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 '<!-- blind set 29: %s -->' % comment,
                 '<semantic_map frame="robot">']
        for r in rows:
            i, n, c, s, x, y, size = r[:7]
            z = 0.650 if is_container(r) else 0.625 + size / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z, size))
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, name + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    write()
    print('wrote', ', '.join(sorted(SCENES)))
