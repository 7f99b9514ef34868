"""Writes the five scene maps of blind set 23 (objects z = 0.625 + size/2, containers z = 0.650)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONTAINERS = {'bin', 'box', 'tray', 'basket', 'bowl', 'bucket', '桶', '篮子', '盒子', '托盘', '碗', '垃圾桶'}

# id, name, color, shape, x, y, size
SCENES = {
 'bolt_counter': ("blind set 23: hardware-store counter. Front row 5 nuts silver/black/silver/silver/black; "
  "row 2 bolts big silver 6 / small silver 7 / small black 8, washers silver 9 / black 10; row 3 padlocks big red 11 / "
  "small red 12 / small blue 13, silver hinge 14. THREE GREY BUCKETS in a line at the back, left 15 (a silver nut 20 inside), "
  "middle 16 (a silver washer 21 inside), right 17; red box front right 18; yellow tray front left 19 (a small blue padlock 22 inside).", [
  (1, 'nut', 'silver', 'cylinder', 0.290, 0.240, 0.040),
  (2, 'nut', 'black', 'cylinder', 0.290, 0.120, 0.040),
  (3, 'nut', 'silver', 'cylinder', 0.290, 0.000, 0.040),
  (4, 'nut', 'silver', 'cylinder', 0.290, -0.120, 0.040),
  (5, 'nut', 'black', 'cylinder', 0.290, -0.240, 0.040),
  (6, 'bolt', 'silver', 'cylinder', 0.430, 0.260, 0.120),
  (7, 'bolt', 'silver', 'cylinder', 0.430, 0.120, 0.070),
  (8, 'bolt', 'black', 'cylinder', 0.430, -0.010, 0.070),
  (9, 'washer', 'silver', 'cylinder', 0.430, -0.140, 0.045),
  (10, 'washer', 'black', 'cylinder', 0.430, -0.260, 0.045),
  (11, 'padlock', 'red', 'box', 0.580, 0.200, 0.090),
  (12, 'padlock', 'red', 'box', 0.580, 0.060, 0.060),
  (13, 'padlock', 'blue', 'box', 0.580, -0.080, 0.060),
  (14, 'hinge', 'silver', 'box', 0.580, -0.230, 0.100),
  (15, 'bucket', 'grey', 'cylinder', 0.800, 0.400, 0.220),
  (16, 'bucket', 'grey', 'cylinder', 0.800, 0.000, 0.220),
  (17, 'bucket', 'grey', 'cylinder', 0.800, -0.400, 0.220),
  (18, 'box', 'red', 'box', 0.350, -0.570, 0.260),
  (19, 'tray', 'yellow', 'box', 0.360, 0.570, 0.260),
  (20, 'nut', 'silver', 'cylinder', 0.790, 0.420, 0.040),
  (21, 'washer', 'silver', 'cylinder', 0.810, -0.010, 0.045),
  (22, 'padlock', 'blue', 'box', 0.350, 0.560, 0.060),
 ]),
 'spice_rack': ("blind set 23: kitchen spice rack. Front row of SIX jars red/brown/green/red/brown/red (one size); row 2 pepper "
  "mills big black 7 / small black 8 / small white 9, brown nutmeg 10; row 3 bay-leaf packets green 11 / green 12 / brown 13, "
  "white jar 14. TWO BROWN BASKETS, front left 15 (a green packet 20 inside) and back right 16; green tray back left 17 "
  "(a red jar 19 inside); white bowl front right 18.", [
  (1, 'jar', 'red', 'cylinder', 0.300, 0.275, 0.070),
  (2, 'jar', 'brown', 'cylinder', 0.300, 0.165, 0.070),
  (3, 'jar', 'green', 'cylinder', 0.300, 0.055, 0.070),
  (4, 'jar', 'red', 'cylinder', 0.300, -0.055, 0.070),
  (5, 'jar', 'brown', 'cylinder', 0.300, -0.165, 0.070),
  (6, 'jar', 'red', 'cylinder', 0.300, -0.275, 0.070),
  (7, 'mill', 'black', 'cylinder', 0.460, 0.230, 0.180),
  (8, 'mill', 'black', 'cylinder', 0.460, 0.060, 0.120),
  (9, 'mill', 'white', 'cylinder', 0.460, -0.090, 0.120),
  (10, 'nutmeg', 'brown', 'sphere', 0.460, -0.230, 0.050),
  (11, 'packet', 'green', 'box', 0.620, 0.180, 0.100),
  (12, 'packet', 'green', 'box', 0.620, 0.040, 0.100),
  (13, 'packet', 'brown', 'box', 0.620, -0.100, 0.100),
  (14, 'jar', 'white', 'cylinder', 0.620, -0.250, 0.070),
  (15, 'basket', 'brown', 'box', 0.330, 0.560, 0.260),
  (16, 'basket', 'brown', 'box', 0.780, -0.480, 0.260),
  (17, 'tray', 'green', 'box', 0.790, 0.410, 0.280),
  (18, 'bowl', 'white', 'cylinder', 0.340, -0.560, 0.220),
  (19, 'jar', 'red', 'cylinder', 0.780, 0.430, 0.070),
  (20, 'packet', 'green', 'box', 0.320, 0.550, 0.100),
 ]),
 'sushi_bar': ("blind set 23: sushi bar counter. Front row 5 nigiri orange/red/orange/yellow/white (one size); row 2 rolls big "
  "black 6 / small black 7 / small green 8 / small green 9; row 3 wasabi dishes green 10 / green 11, cups white 12 / green 13. "
  "TWO BLACK TRAYS on the right at the same y, front 14 and back 15; red bowl back left 16 (a wasabi dish 18 inside); brown box front "
  "left 17 (a small black roll 19 inside).", [
  (1, 'nigiri', 'orange', 'box', 0.300, 0.240, 0.070),
  (2, 'nigiri', 'red', 'box', 0.300, 0.120, 0.070),
  (3, 'nigiri', 'orange', 'box', 0.300, 0.000, 0.070),
  (4, 'nigiri', 'yellow', 'box', 0.300, -0.120, 0.070),
  (5, 'nigiri', 'white', 'box', 0.300, -0.240, 0.070),
  (6, 'roll', 'black', 'cylinder', 0.450, 0.230, 0.100),
  (7, 'roll', 'black', 'cylinder', 0.450, 0.100, 0.060),
  (8, 'roll', 'green', 'cylinder', 0.450, -0.030, 0.060),
  (9, 'roll', 'green', 'cylinder', 0.450, -0.150, 0.060),
  (10, 'wasabi', 'green', 'cylinder', 0.600, 0.150, 0.050),
  (11, 'wasabi', 'green', 'cylinder', 0.600, 0.030, 0.050),
  (12, 'cup', 'white', 'cylinder', 0.600, -0.100, 0.080),
  (13, 'cup', 'green', 'cylinder', 0.600, -0.230, 0.080),
  (14, 'tray', 'black', 'box', 0.330, -0.500, 0.280),
  (15, 'tray', 'black', 'box', 0.790, -0.500, 0.280),
  (16, 'bowl', 'red', 'cylinder', 0.790, 0.430, 0.220),
  (17, 'box', 'brown', 'box', 0.340, 0.570, 0.240),
  (18, 'wasabi', 'green', 'cylinder', 0.780, 0.440, 0.050),
  (19, 'roll', 'black', 'cylinder', 0.330, 0.560, 0.060),
 ]),
 'zh_xiyifang': ("blind set 23: 洗衣房 (Chinese values). Front row of SIX 晾衣夹 红/蓝/红/黄/蓝/红; row 2 手套 大黄 7 / 小黄 8 / "
  "小蓝 9, 黄海绵 10; row 3 袜子 白 11 / 黑 12 / 白 13, 绿海绵 14. 白桶 front right 15; TWO BLUE 篮子 at the back, right 16 "
  "(empty) and left 17 (a 白袜子 19 and a 红晾衣夹 20 inside); 红盒子 front left 18.", [
  (1, '晾衣夹', '红色', 'box', 0.300, 0.275, 0.050),
  (2, '晾衣夹', '蓝色', 'box', 0.300, 0.165, 0.050),
  (3, '晾衣夹', '红色', 'box', 0.300, 0.055, 0.050),
  (4, '晾衣夹', '黄色', 'box', 0.300, -0.055, 0.050),
  (5, '晾衣夹', '蓝色', 'box', 0.300, -0.165, 0.050),
  (6, '晾衣夹', '红色', 'box', 0.300, -0.275, 0.050),
  (7, '手套', '黄色', 'irregular', 0.450, 0.240, 0.200),
  (8, '手套', '黄色', 'irregular', 0.450, 0.060, 0.140),
  (9, '手套', '蓝色', 'irregular', 0.450, -0.110, 0.140),
  (10, '海绵', '黄色', 'box', 0.450, -0.270, 0.100),
  (11, '袜子', '白色', 'irregular', 0.620, 0.200, 0.110),
  (12, '袜子', '黑色', 'irregular', 0.620, 0.060, 0.110),
  (13, '袜子', '白色', 'irregular', 0.620, -0.080, 0.110),
  (14, '海绵', '绿色', 'box', 0.620, -0.220, 0.100),
  (15, '桶', '白色', 'cylinder', 0.340, -0.560, 0.260),
  (16, '篮子', '蓝色', 'box', 0.790, -0.430, 0.300),
  (17, '篮子', '蓝色', 'box', 0.790, 0.420, 0.300),
  (18, '盒子', '红色', 'box', 0.350, 0.570, 0.240),
  (19, '袜子', '白色', 'irregular', 0.780, 0.440, 0.110),
  (20, '晾衣夹', '红色', 'box', 0.810, 0.390, 0.050),
 ]),
 'zh_wujinpu': ("blind set 23: 五金铺柜台 (Chinese values). Front row 5 螺母 银/银/黑/银/黄; row 2 挂锁 大红 6 / 小红 7 / 小黑 8, "
  "银螺栓 9; row 3 合页 银 10 / 黑 11, 垫圈 黑 12 / 银 13. TWO GREY 托盘 on the left at the same y, front 14 and back 15 (a 银螺母 18 and a "
  "银合页 19 inside); 绿桶 front right 16; 红盒子 back right 17 (a 小红挂锁 20 inside).", [
  (1, '螺母', '银色', 'cylinder', 0.300, 0.250, 0.040),
  (2, '螺母', '银色', 'cylinder', 0.300, 0.125, 0.040),
  (3, '螺母', '黑色', 'cylinder', 0.300, 0.000, 0.040),
  (4, '螺母', '银色', 'cylinder', 0.300, -0.125, 0.040),
  (5, '螺母', '黄色', 'cylinder', 0.300, -0.250, 0.040),
  (6, '挂锁', '红色', 'box', 0.440, 0.230, 0.100),
  (7, '挂锁', '红色', 'box', 0.440, 0.090, 0.060),
  (8, '挂锁', '黑色', 'box', 0.440, -0.040, 0.060),
  (9, '螺栓', '银色', 'cylinder', 0.440, -0.180, 0.090),
  (10, '合页', '银色', 'box', 0.590, 0.170, 0.100),
  (11, '合页', '黑色', 'box', 0.590, 0.020, 0.100),
  (12, '垫圈', '黑色', 'cylinder', 0.590, -0.120, 0.040),
  (13, '垫圈', '银色', 'cylinder', 0.590, -0.230, 0.040),
  (14, '托盘', '灰色', 'box', 0.340, 0.500, 0.280),
  (15, '托盘', '灰色', 'box', 0.790, 0.500, 0.280),
  (16, '桶', '绿色', 'cylinder', 0.350, -0.560, 0.240),
  (17, '盒子', '红色', 'box', 0.790, -0.420, 0.260),
  (18, '螺母', '银色', 'cylinder', 0.780, 0.520, 0.040),
  (19, '合页', '银色', 'box', 0.810, 0.480, 0.100),
  (20, '挂锁', '红色', 'box', 0.790, -0.410, 0.060),
 ]),
}


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- {comment} -->', '<semantic_map frame="robot">']
        for i, n, c, sh, x, y, s in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + s / 2
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" '
                         f'z="{z:.4f}" size="{s:.3f}"/>')
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, name + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    write()
