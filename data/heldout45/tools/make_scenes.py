"""Writes the five h45 scenes (contracts §1). Objects at z = 0.625 + size/2, containers at 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONT = {'basket', 'box', 'tray', 'bowl', 'bucket', 'bin', '篮子', '盒子', '托盘', '碗', '桶'}

# (id, name, color, shape, x, y, size)
SCENES = {
'cutting_table': ("blind set 45: a tailor's cutting table, crowded (16 loose). Front row 5 buttons red/black/white/red/red; "
  "row 2 spools big blue 6 / small blue 7 / small yellow 8, red pincushion 9, white chalk 10; row 3 scraps blue 11 / white 12 / red 13, "
  "silver scissors 14; back row silver thimble 15, blue chalk 16. TWO BROWN BASKETS at the back at the same x, left (17) and right (18); "
  "white box front right (19) holding a red button 21 and a small blue spool 22; yellow tray front left (20), empty.", [
  (1, 'button', 'red', 'cylinder', 0.290, 0.250, 0.030),
  (2, 'button', 'black', 'cylinder', 0.290, 0.140, 0.030),
  (3, 'button', 'white', 'cylinder', 0.290, 0.035, 0.030),
  (4, 'button', 'red', 'cylinder', 0.290, -0.075, 0.030),
  (5, 'button', 'red', 'cylinder', 0.290, -0.185, 0.030),
  (6, 'spool', 'blue', 'cylinder', 0.430, 0.240, 0.080),
  (7, 'spool', 'blue', 'cylinder', 0.430, 0.110, 0.050),
  (8, 'spool', 'yellow', 'cylinder', 0.430, -0.010, 0.050),
  (9, 'pincushion', 'red', 'sphere', 0.430, -0.150, 0.090),
  (10, 'chalk', 'white', 'box', 0.430, -0.280, 0.050),
  (11, 'scrap', 'blue', 'box', 0.575, 0.230, 0.140),
  (12, 'scrap', 'white', 'box', 0.575, 0.070, 0.140),
  (13, 'scrap', 'red', 'box', 0.575, -0.090, 0.140),
  (14, 'scissors', 'silver', 'box', 0.575, -0.260, 0.180),
  (15, 'thimble', 'silver', 'cylinder', 0.715, 0.120, 0.025),
  (16, 'chalk', 'blue', 'box', 0.715, -0.040, 0.050),
  (17, 'basket', 'brown', 'box', 0.790, 0.430, 0.280),
  (18, 'basket', 'brown', 'box', 0.790, -0.430, 0.280),
  (19, 'box', 'white', 'box', 0.330, -0.500, 0.240),
  (20, 'tray', 'yellow', 'box', 0.350, 0.490, 0.260),
  (21, 'button', 'red', 'cylinder', 0.310, -0.480, 0.030),
  (22, 'spool', 'blue', 'cylinder', 0.350, -0.530, 0.050),
 ]),
'hemming_table': ("blind set 45: hemming table. Front row 4 bobbins white/green/white/white (even, middle white = 3); row 2 pincushions "
  "big red 5 / small red 6 / small green 7, black scissors 8; row 3 buttons big green 9 / small green 10 / small white 11 / big black 12, "
  "red ribbon 13. TWO WHITE BOXES on a diagonal, front left (14) and back right (15); green bowl back left (16) holding a white bobbin 18 "
  "and a small green button 19; red basket front right (17), empty.", [
  (1, 'bobbin', 'white', 'cylinder', 0.310, 0.210, 0.025),
  (2, 'bobbin', 'green', 'cylinder', 0.310, 0.090, 0.025),
  (3, 'bobbin', 'white', 'cylinder', 0.310, -0.030, 0.025),
  (4, 'bobbin', 'white', 'cylinder', 0.310, -0.150, 0.025),
  (5, 'pincushion', 'red', 'sphere', 0.455, 0.230, 0.100),
  (6, 'pincushion', 'red', 'sphere', 0.455, 0.080, 0.060),
  (7, 'pincushion', 'green', 'sphere', 0.455, -0.060, 0.060),
  (8, 'scissors', 'black', 'box', 0.455, -0.230, 0.200),
  (9, 'button', 'green', 'cylinder', 0.610, 0.200, 0.045),
  (10, 'button', 'green', 'cylinder', 0.610, 0.090, 0.025),
  (11, 'button', 'white', 'cylinder', 0.610, -0.020, 0.025),
  (12, 'button', 'black', 'cylinder', 0.610, -0.130, 0.045),
  (13, 'ribbon', 'red', 'box', 0.610, -0.270, 0.120),
  (14, 'box', 'white', 'box', 0.330, 0.500, 0.240),
  (15, 'box', 'white', 'box', 0.765, -0.455, 0.240),
  (16, 'bowl', 'green', 'cylinder', 0.790, 0.440, 0.220),
  (17, 'basket', 'red', 'box', 0.340, -0.500, 0.260),
  (18, 'bobbin', 'white', 'cylinder', 0.770, 0.460, 0.025),
  (19, 'button', 'green', 'cylinder', 0.805, 0.415, 0.025),
 ]),
'alteration_shop': ("blind set 45: alteration shop. Front row 4 scraps pink/blue/pink/grey (even; two pinks); row 2 spools big pink 5 / "
  "small pink 6 / small grey 7, thimbles gold 8 / silver 9, blue pincushion 10; row 3 buttons pink 11 / blue 12 / pink 13, silver scissors 14. "
  "THREE BROWN BASKETS in a line at the back, left (15, holding a pink button 19 and a grey scrap 20), middle (16, holding a silver thimble 21) "
  "and right (17, empty); pink box front left (18), empty.", [
  (1, 'scrap', 'pink', 'box', 0.300, 0.240, 0.120),
  (2, 'scrap', 'blue', 'box', 0.300, 0.100, 0.120),
  (3, 'scrap', 'pink', 'box', 0.300, -0.040, 0.120),
  (4, 'scrap', 'grey', 'box', 0.300, -0.180, 0.120),
  (5, 'spool', 'pink', 'cylinder', 0.450, 0.240, 0.075),
  (6, 'spool', 'pink', 'cylinder', 0.450, 0.130, 0.045),
  (7, 'spool', 'grey', 'cylinder', 0.450, 0.030, 0.045),
  (8, 'thimble', 'gold', 'cylinder', 0.450, -0.070, 0.025),
  (9, 'thimble', 'silver', 'cylinder', 0.450, -0.160, 0.025),
  (10, 'pincushion', 'blue', 'sphere', 0.450, -0.270, 0.080),
  (11, 'button', 'pink', 'cylinder', 0.590, 0.150, 0.030),
  (12, 'button', 'blue', 'cylinder', 0.590, 0.040, 0.030),
  (13, 'button', 'pink', 'cylinder', 0.590, -0.070, 0.030),
  (14, 'scissors', 'silver', 'box', 0.590, -0.230, 0.200),
  (15, 'basket', 'brown', 'box', 0.790, 0.400, 0.240),
  (16, 'basket', 'brown', 'box', 0.790, 0.000, 0.240),
  (17, 'basket', 'brown', 'box', 0.790, -0.400, 0.240),
  (18, 'box', 'pink', 'box', 0.345, 0.510, 0.220),
  (19, 'button', 'pink', 'cylinder', 0.775, 0.420, 0.030),
  (20, 'scrap', 'grey', 'box', 0.805, 0.375, 0.120),
  (21, 'thimble', 'silver', 'cylinder', 0.790, 0.015, 0.025),
 ]),
'zh_caifengtai': ("blind set 45: 裁缝台 (Chinese values). 前排 6 个扣子 红/白/红/黑/红/白 (even; 红 1,3,5 middle 3); 第二排 线轴 大蓝 7 / "
  "小蓝 8 / 小黄 9, 红针插 10, 银锥子 11; 第三排 布头 蓝 12 / 白 13 / 蓝 14, 黑剪刀 15. TWO RED 盒子 at the front, left (16) and right (17), "
  "same x; 蓝篮子 back left (18) holding a 红扣子 20 and a 小蓝线轴 21; 黄托盘 back right (19), empty.", [
  (1, '扣子', '红色', '圆柱体', 0.295, 0.275, 0.030),
  (2, '扣子', '白色', '圆柱体', 0.295, 0.165, 0.030),
  (3, '扣子', '红色', '圆柱体', 0.295, 0.055, 0.030),
  (4, '扣子', '黑色', '圆柱体', 0.295, -0.055, 0.030),
  (5, '扣子', '红色', '圆柱体', 0.295, -0.165, 0.030),
  (6, '扣子', '白色', '圆柱体', 0.295, -0.275, 0.030),
  (7, '线轴', '蓝色', '圆柱体', 0.445, 0.230, 0.080),
  (8, '线轴', '蓝色', '圆柱体', 0.445, 0.100, 0.050),
  (9, '线轴', '黄色', '圆柱体', 0.445, -0.020, 0.050),
  (10, '针插', '红色', '球体', 0.445, -0.150, 0.090),
  (11, '锥子', '银色', '圆柱体', 0.445, -0.280, 0.100),
  (12, '布头', '蓝色', '长方体', 0.600, 0.200, 0.130),
  (13, '布头', '白色', '长方体', 0.600, 0.040, 0.130),
  (14, '布头', '蓝色', '长方体', 0.600, -0.120, 0.130),
  (15, '剪刀', '黑色', '长方体', 0.600, -0.290, 0.190),
  (16, '盒子', '红色', '长方体', 0.330, 0.520, 0.240),
  (17, '盒子', '红色', '长方体', 0.330, -0.520, 0.240),
  (18, '篮子', '蓝色', '长方体', 0.790, 0.250, 0.260),
  (19, '托盘', '黄色', '长方体', 0.770, -0.395, 0.260),
  (20, '扣子', '红色', '圆柱体', 0.775, 0.270, 0.030),
  (21, '线轴', '蓝色', '圆柱体', 0.810, 0.220, 0.050),
 ]),
'zh_buliaozhuo': ("blind set 45: 布料桌 (Chinese values). 前排 5 个纽扣 绿/绿/白/绿/黑 (middle 3; 绿 1,2,4 middle 2); 第二排 线团 大红 6 / "
  "小红 7 / 小绿 8, 黄皮尺 9; 第三排 碎布 白 10 / 红 11 / 白 12, 银剪刀 13. TWO YELLOW 篮子 on the right at the same y, front (14) and back (15); "
  "红盒子 front left (16) holding a 绿纽扣 18 and a 小红线团 19; 白碗 back left (17), empty.", [
  (1, '纽扣', '绿色', '圆柱体', 0.305, 0.240, 0.030),
  (2, '纽扣', '绿色', '圆柱体', 0.305, 0.130, 0.030),
  (3, '纽扣', '白色', '圆柱体', 0.305, 0.020, 0.030),
  (4, '纽扣', '绿色', '圆柱体', 0.305, -0.090, 0.030),
  (5, '纽扣', '黑色', '圆柱体', 0.305, -0.200, 0.030),
  (6, '线团', '红色', '球体', 0.460, 0.230, 0.110),
  (7, '线团', '红色', '球体', 0.460, 0.090, 0.070),
  (8, '线团', '绿色', '球体', 0.460, -0.040, 0.070),
  (9, '皮尺', '黄色', '圆柱体', 0.460, -0.180, 0.090),
  (10, '碎布', '白色', '长方体', 0.615, 0.190, 0.130),
  (11, '碎布', '红色', '长方体', 0.615, 0.030, 0.130),
  (12, '碎布', '白色', '长方体', 0.615, -0.130, 0.130),
  (13, '剪刀', '银色', '长方体', 0.615, -0.290, 0.180),
  (14, '篮子', '黄色', '长方体', 0.330, -0.500, 0.260),
  (15, '篮子', '黄色', '长方体', 0.780, -0.500, 0.260),
  (16, '盒子', '红色', '长方体', 0.350, 0.505, 0.240),
  (17, '碗', '白色', '圆柱体', 0.780, 0.450, 0.220),
  (18, '纽扣', '绿色', '圆柱体', 0.330, 0.490, 0.030),
  (19, '线团', '红色', '球体', 0.370, 0.530, 0.070),
 ]),
}

def z_of(name, size):
    return 0.650 if name in CONT else 0.625 + size / 2

def main():
    os.makedirs(OUT, exist_ok=True)
    for sc, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- {comment} -->', '<semantic_map frame="robot">']
        ids = set()
        for (i, n, c, s, x, y, size) in objs:
            assert i not in ids; ids.add(i)
            assert 0.25 <= x <= 0.88 and -0.62 <= y <= 0.62, (sc, i)
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" x="{x:.3f}" y="{y:.3f}" '
                         f'z="{z_of(n, size):.4f}" size="{size:.3f}"/>')
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, sc + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')
        print('wrote', sc, len(objs))

if __name__ == '__main__':
    main()
