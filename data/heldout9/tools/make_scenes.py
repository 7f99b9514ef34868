"""Writes the five maps of blind set 9 (objects at z = 0.625 + size/2, containers at z = 0.650)."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONT = {'box', 'bowl', 'bucket', 'basket', 'tray', 'bin', '盒子', '桶', '托盘', '篮子', '碗'}

SCENES = {
 'washstand': ("Wash stand: front row of 5 toothbrushes; row 2 soaps (big pink, small pink, small green) "
               "and yellow sponges big/small; row 3 towel, razor, comb. Two BLUE boxes on the right, one at "
               "the front (14) and one at the back (15); a pink bowl on the left holds a green sponge (17) "
               "and a white soap (18).", [
  (1, 'toothbrush', 'blue', 'cylinder', 0.300, 0.250, 0.180),
  (2, 'toothbrush', 'red', 'cylinder', 0.300, 0.120, 0.180),
  (3, 'toothbrush', 'blue', 'cylinder', 0.300, -0.010, 0.180),
  (4, 'toothbrush', 'green', 'cylinder', 0.300, -0.140, 0.180),
  (5, 'toothbrush', 'yellow', 'cylinder', 0.300, -0.270, 0.180),
  (6, 'soap', 'pink', 'box', 0.450, 0.230, 0.090),
  (7, 'soap', 'pink', 'box', 0.450, 0.100, 0.060),
  (8, 'soap', 'green', 'box', 0.450, -0.030, 0.060),
  (9, 'sponge', 'yellow', 'box', 0.450, -0.180, 0.120),
  (10, 'sponge', 'yellow', 'box', 0.450, -0.320, 0.080),
  (11, 'towel', 'white', 'box', 0.620, 0.180, 0.200),
  (12, 'razor', 'silver', 'cylinder', 0.620, -0.040, 0.150),
  (13, 'comb', 'black', 'box', 0.620, -0.220, 0.150),
  (14, 'box', 'blue', 'box', 0.330, -0.560, 0.260),
  (15, 'box', 'blue', 'box', 0.760, -0.480, 0.260),
  (16, 'bowl', 'pink', 'cylinder', 0.420, 0.560, 0.220),
  (17, 'sponge', 'green', 'box', 0.400, 0.580, 0.080),
  (18, 'soap', 'white', 'box', 0.450, 0.530, 0.060)]),
 'workbench': ("Workbench: front row of 4 screwdrivers (red, yellow, red, black); row 2 wrenches (big, small, "
               "small, all silver) and black tape; row 3 yellow tape, black hammer, red pliers. Two RED boxes, "
               "left (12) and right (13); a grey bucket at the back (14) holds silver tape (15) and a blue "
               "screwdriver (16).", [
  (1, 'screwdriver', 'red', 'cylinder', 0.300, 0.280, 0.200),
  (2, 'screwdriver', 'yellow', 'cylinder', 0.300, 0.140, 0.200),
  (3, 'screwdriver', 'red', 'cylinder', 0.300, 0.000, 0.200),
  (4, 'screwdriver', 'black', 'cylinder', 0.300, -0.140, 0.200),
  (5, 'wrench', 'silver', 'box', 0.470, 0.260, 0.220),
  (6, 'wrench', 'silver', 'box', 0.470, 0.090, 0.140),
  (7, 'wrench', 'silver', 'box', 0.470, -0.080, 0.140),
  (8, 'tape', 'black', 'cylinder', 0.470, -0.250, 0.100),
  (9, 'tape', 'yellow', 'cylinder', 0.640, 0.220, 0.100),
  (10, 'hammer', 'black', 'box', 0.640, 0.030, 0.280),
  (11, 'pliers', 'red', 'box', 0.640, -0.200, 0.180),
  (12, 'box', 'red', 'box', 0.400, 0.580, 0.260),
  (13, 'box', 'red', 'box', 0.400, -0.580, 0.260),
  (14, 'bucket', 'grey', 'cylinder', 0.820, 0.000, 0.240),
  (15, 'tape', 'silver', 'cylinder', 0.800, 0.030, 0.100),
  (16, 'screwdriver', 'blue', 'cylinder', 0.830, -0.040, 0.200)]),
 'fruit_stall': ("Crowded fruit stall, 17 objects on the table: front row figs (purple, purple, green, purple) "
                 "and 2 dates; row 2 limes x2, a lemon, 2 persimmons, an orange; row 3 melons (big green, small "
                 "green, small yellow) and a pomegranate. Brown basket (left), brown box (right), orange bowl "
                 "(back) with a lime inside (20).", [
  (1, 'fig', 'purple', 'sphere', 0.300, 0.240, 0.050),
  (2, 'fig', 'purple', 'sphere', 0.300, 0.135, 0.050),
  (3, 'fig', 'green', 'sphere', 0.300, 0.020, 0.050),
  (4, 'fig', 'purple', 'sphere', 0.300, -0.090, 0.050),
  (5, 'date', 'brown', 'ellipsoid', 0.300, -0.200, 0.040),
  (6, 'date', 'brown', 'ellipsoid', 0.300, -0.300, 0.040),
  (7, 'lime', 'green', 'sphere', 0.450, 0.250, 0.060),
  (8, 'lime', 'green', 'sphere', 0.450, 0.130, 0.060),
  (9, 'lemon', 'yellow', 'ellipsoid', 0.450, 0.010, 0.070),
  (10, 'persimmon', 'orange', 'sphere', 0.450, -0.110, 0.080),
  (11, 'persimmon', 'orange', 'sphere', 0.450, -0.230, 0.080),
  (12, 'orange', 'orange', 'sphere', 0.450, -0.350, 0.085),
  (13, 'melon', 'green', 'sphere', 0.620, 0.200, 0.200),
  (14, 'melon', 'green', 'sphere', 0.620, 0.010, 0.150),
  (15, 'melon', 'yellow', 'sphere', 0.620, -0.170, 0.150),
  (16, 'pomegranate', 'red', 'sphere', 0.620, -0.340, 0.100),
  (17, 'basket', 'brown', 'box', 0.380, 0.600, 0.260),
  (18, 'box', 'brown', 'box', 0.380, -0.600, 0.260),
  (19, 'bowl', 'orange', 'cylinder', 0.810, 0.200, 0.240),
  (20, 'lime', 'green', 'sphere', 0.800, 0.210, 0.060)]),
 'zh_wanju': ("玩具桌: 前排骰子 白/白/红/白; 第二排汽车 红大/红小/蓝小 + 绿陀螺; 第三排娃娃 粉大/粉小/黄小 + 黄陀螺. "
              "红盒子 (左), 蓝桶 (右), 白托盘 (后, 里面有一个白骰子 16 和一个绿骰子 17).", [
  (1, '骰子', '白色', '方形', 0.300, 0.200, 0.030),
  (2, '骰子', '白色', '方形', 0.300, 0.080, 0.030),
  (3, '骰子', '红色', '方形', 0.300, -0.040, 0.030),
  (4, '骰子', '白色', '方形', 0.300, -0.160, 0.030),
  (5, '汽车', '红色', '箱形', 0.450, 0.250, 0.150),
  (6, '汽车', '红色', '箱形', 0.450, 0.080, 0.090),
  (7, '汽车', '蓝色', '箱形', 0.450, -0.080, 0.090),
  (8, '陀螺', '绿色', '圆锥', 0.450, -0.240, 0.060),
  (9, '娃娃', '粉色', '圆柱', 0.620, 0.200, 0.250),
  (10, '娃娃', '粉色', '圆柱', 0.620, 0.020, 0.160),
  (11, '娃娃', '黄色', '圆柱', 0.620, -0.160, 0.160),
  (12, '陀螺', '黄色', '圆锥', 0.620, -0.320, 0.060),
  (13, '盒子', '红色', '箱形', 0.380, 0.580, 0.260),
  (14, '桶', '蓝色', '圆柱', 0.400, -0.580, 0.240),
  (15, '托盘', '白色', '箱形', 0.795, 0.000, 0.300),
  (16, '骰子', '白色', '方形', 0.790, 0.030, 0.030),
  (17, '骰子', '绿色', '方形', 0.810, -0.040, 0.030)]),
 'zh_lingshi': ("零食桌: 前排柿子 橙/橙/青 + 橙子 + 红枣; 第二排饼干 棕大/棕小/白小 + 巧克力 + 红枣; 第三排糖 红/红/绿 + 黄薯片. "
                "黄篮子 (左), 橙色碗 (右), 蓝盒子 (左后, 里面有蓝薯片 18 和白糖 19).", [
  (1, '柿子', '橙色', '球形', 0.300, 0.230, 0.080),
  (2, '柿子', '橙色', '球形', 0.300, 0.110, 0.080),
  (3, '柿子', '绿色', '球形', 0.300, -0.010, 0.080),
  (4, '橙子', '橙色', '球形', 0.300, -0.140, 0.085),
  (5, '枣', '红色', '椭球', 0.300, -0.260, 0.035),
  (6, '饼干', '棕色', '圆柱', 0.460, 0.240, 0.090),
  (7, '饼干', '棕色', '圆柱', 0.460, 0.110, 0.060),
  (8, '饼干', '白色', '圆柱', 0.460, -0.020, 0.060),
  (9, '巧克力', '棕色', '箱形', 0.460, -0.160, 0.100),
  (10, '枣', '红色', '椭球', 0.460, -0.300, 0.035),
  (11, '糖', '红色', '球形', 0.630, 0.150, 0.030),
  (12, '糖', '红色', '球形', 0.630, 0.020, 0.030),
  (13, '糖', '绿色', '球形', 0.630, -0.110, 0.030),
  (14, '薯片', '黄色', '箱形', 0.630, -0.280, 0.200),
  (15, '篮子', '黄色', '箱形', 0.350, 0.580, 0.260),
  (16, '碗', '橙色', '圆柱', 0.350, -0.580, 0.220),
  (17, '盒子', '蓝色', '箱形', 0.800, 0.350, 0.260),
  (18, '薯片', '蓝色', '箱形', 0.790, 0.360, 0.200),
  (19, '糖', '白色', '球形', 0.810, 0.320, 0.030)]),
}

def write():
    for key, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', '<!-- blind set 9: %s -->' % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, size) in objs:
            z = 0.650 if n in CONT else 0.625 + size / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z, size))
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, key + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')

if __name__ == '__main__':
    write()
