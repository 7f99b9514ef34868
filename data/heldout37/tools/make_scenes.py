"""Writes the five maps of blind set 37. Objects at z = 0.625 + size/2, containers at 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONT = {'tray', 'box', 'basket', 'bowl', 'bucket', 'bin', '托盘', '盒子', '篮子', '碗', '桶', '垃圾桶'}

# (id, name, color, shape, x, y, size)
SCENES = {
 'bakery_counter': ("blind set 37: bakery counter (crowded, 15 loose). Front row 5 meringues pink/white/yellow/pink/pink; "
   "row 2 cakes big brown 6 / small brown 7 / small white 8, silver tongs 9; row 3 yellow madeleines 10, 11, brown crumpet 12, "
   "yellow strudel 13; back row flapjacks brown 14 / yellow 15. Silver tray front left (16); TWO WHITE BOXES on the right at the "
   "same y, front (17) and back (18, holding a pink meringue 22); brown basket back left (19) holding a crumpet 20 and a madeleine 21.", [
  (1, 'meringue', 'pink', 'sphere', 0.300, 0.260, 0.060),
  (2, 'meringue', 'white', 'sphere', 0.300, 0.130, 0.060),
  (3, 'meringue', 'yellow', 'sphere', 0.300, 0.000, 0.060),
  (4, 'meringue', 'pink', 'sphere', 0.300, -0.130, 0.060),
  (5, 'meringue', 'pink', 'sphere', 0.300, -0.260, 0.060),
  (6, 'cake', 'brown', 'cylinder', 0.450, 0.250, 0.180),
  (7, 'cake', 'brown', 'cylinder', 0.450, 0.080, 0.110),
  (8, 'cake', 'white', 'cylinder', 0.450, -0.070, 0.110),
  (9, 'tongs', 'silver', 'box', 0.450, -0.280, 0.180),
  (10, 'madeleine', 'yellow', 'box', 0.600, 0.240, 0.070),
  (11, 'madeleine', 'yellow', 'box', 0.600, 0.100, 0.070),
  (12, 'crumpet', 'brown', 'cylinder', 0.600, -0.040, 0.080),
  (13, 'strudel', 'yellow', 'box', 0.600, -0.200, 0.150),
  (14, 'flapjack', 'brown', 'box', 0.740, 0.120, 0.090),
  (15, 'flapjack', 'yellow', 'box', 0.740, -0.020, 0.090),
  (16, 'tray', 'silver', 'box', 0.330, 0.530, 0.280),
  (17, 'box', 'white', 'box', 0.340, -0.500, 0.260),
  (18, 'box', 'white', 'box', 0.760, -0.500, 0.260),
  (19, 'basket', 'brown', 'box', 0.770, 0.440, 0.300),
  (20, 'crumpet', 'brown', 'cylinder', 0.740, 0.400, 0.080),
  (21, 'madeleine', 'yellow', 'box', 0.810, 0.480, 0.070),
  (22, 'meringue', 'pink', 'sphere', 0.760, -0.500, 0.060),
 ]),
 'jewellery_bench': ("blind set 37: jeweller's workbench. Front row 4 rings gold/silver/gold/gold (even row); row 2 bangles big silver 5 / "
   "small silver 6 / small gold 7, black loupe 8; row 3 brooches green 9 / red 10 / green 11, red pendant 12; back row silver mandrel 13, "
   "gold locket 14. TWO RED BOWLS, front right (15) and back left (16, holding a gold bangle 21); black tray back right (17) holding a "
   "silver ring 19 and a red brooch 20; blue box front left (18).", [
  (1, 'ring', 'gold', 'torus', 0.290, 0.210, 0.040),
  (2, 'ring', 'silver', 'torus', 0.290, 0.070, 0.040),
  (3, 'ring', 'gold', 'torus', 0.290, -0.070, 0.040),
  (4, 'ring', 'gold', 'torus', 0.290, -0.210, 0.040),
  (5, 'bangle', 'silver', 'torus', 0.430, 0.240, 0.100),
  (6, 'bangle', 'silver', 'torus', 0.430, 0.100, 0.070),
  (7, 'bangle', 'gold', 'torus', 0.430, -0.040, 0.070),
  (8, 'loupe', 'black', 'cylinder', 0.430, -0.190, 0.060),
  (9, 'brooch', 'green', 'box', 0.570, 0.220, 0.050),
  (10, 'brooch', 'red', 'box', 0.570, 0.080, 0.050),
  (11, 'brooch', 'green', 'box', 0.570, -0.060, 0.050),
  (12, 'pendant', 'red', 'box', 0.570, -0.200, 0.050),
  (13, 'mandrel', 'silver', 'cylinder', 0.710, 0.060, 0.200),
  (14, 'locket', 'gold', 'box', 0.710, -0.120, 0.050),
  (15, 'bowl', 'red', 'cylinder', 0.330, -0.500, 0.200),
  (16, 'bowl', 'red', 'cylinder', 0.740, 0.440, 0.200),
  (17, 'tray', 'black', 'box', 0.760, -0.420, 0.300),
  (18, 'box', 'blue', 'box', 0.330, 0.480, 0.200),
  (19, 'ring', 'silver', 'torus', 0.730, -0.380, 0.040),
  (20, 'brooch', 'red', 'box', 0.800, -0.460, 0.050),
  (21, 'bangle', 'gold', 'torus', 0.740, 0.440, 0.070),
 ]),
 'potting_bench': ("blind set 37: garden potting bench. Front row 6 pansies purple/yellow/purple/white/purple/yellow (even row); row 2 "
   "marigolds big orange 7 / small orange 8 / small yellow 9, red secateurs 10; row 3 green stakes 11, 12, blue kneeler 13; green aloe 14 alone at the back. "
   "Green tray front left (15) holding a white pansy 19 and a small orange marigold 20; orange box front right (16); TWO BLACK BUCKETS "
   "at the back, left (17, holding a yellow pansy 21) and right (18).", [
  (1, 'pansy', 'purple', 'flower', 0.300, 0.275, 0.070),
  (2, 'pansy', 'yellow', 'flower', 0.300, 0.165, 0.070),
  (3, 'pansy', 'purple', 'flower', 0.300, 0.055, 0.070),
  (4, 'pansy', 'white', 'flower', 0.300, -0.055, 0.070),
  (5, 'pansy', 'purple', 'flower', 0.300, -0.165, 0.070),
  (6, 'pansy', 'yellow', 'flower', 0.300, -0.275, 0.070),
  (7, 'marigold', 'orange', 'flower', 0.450, 0.240, 0.120),
  (8, 'marigold', 'orange', 'flower', 0.450, 0.090, 0.080),
  (9, 'marigold', 'yellow', 'flower', 0.450, -0.060, 0.080),
  (10, 'secateurs', 'red', 'box', 0.450, -0.230, 0.160),
  (11, 'stake', 'green', 'cylinder', 0.620, 0.270, 0.200),
  (12, 'stake', 'green', 'cylinder', 0.620, 0.070, 0.200),
  (13, 'kneeler', 'blue', 'box', 0.620, -0.130, 0.180),
  (14, 'aloe', 'green', 'cylinder', 0.760, -0.050, 0.120),
  (15, 'tray', 'green', 'box', 0.330, 0.530, 0.280),
  (16, 'box', 'orange', 'box', 0.340, -0.520, 0.240),
  (17, 'bucket', 'black', 'cylinder', 0.760, 0.460, 0.260),
  (18, 'bucket', 'black', 'cylinder', 0.760, -0.460, 0.260),
  (19, 'pansy', 'white', 'flower', 0.300, 0.500, 0.070),
  (20, 'marigold', 'orange', 'flower', 0.370, 0.570, 0.080),
  (21, 'pansy', 'yellow', 'flower', 0.760, 0.460, 0.070),
 ]),
 'zh_peiyao': ("blind set 37: 药房配药台 (Chinese values). Front row 5 口服液 棕/棕/白/棕/白; row 2 冲剂 大黄 6 / 小黄 7 / 小绿 8, 白量杯 9; "
   "row 3 白棉球 10, 11, 灰血压计 12, 棕膏药 13; back row 药片 粉 14 / 蓝 15. 绿盒子 front left (16) holding a 白棉球 20 and a 棕口服液 21; "
   "黄桶 front right (17); TWO BLUE 篮子 at the back, left (18) and right (19, holding a 粉药片 22).", [
  (1, '口服液', '棕色', '圆柱体', 0.300, 0.260, 0.060),
  (2, '口服液', '棕色', '圆柱体', 0.300, 0.130, 0.060),
  (3, '口服液', '白色', '圆柱体', 0.300, 0.000, 0.060),
  (4, '口服液', '棕色', '圆柱体', 0.300, -0.130, 0.060),
  (5, '口服液', '白色', '圆柱体', 0.300, -0.260, 0.060),
  (6, '冲剂', '黄色', '长方体', 0.450, 0.240, 0.120),
  (7, '冲剂', '黄色', '长方体', 0.450, 0.090, 0.080),
  (8, '冲剂', '绿色', '长方体', 0.450, -0.060, 0.080),
  (9, '量杯', '白色', '圆柱体', 0.450, -0.220, 0.070),
  (10, '棉球', '白色', '球体', 0.600, 0.240, 0.050),
  (11, '棉球', '白色', '球体', 0.600, 0.120, 0.050),
  (12, '血压计', '灰色', '长方体', 0.600, -0.040, 0.200),
  (13, '膏药', '棕色', '长方体', 0.600, -0.230, 0.100),
  (14, '药片', '粉色', '长方体', 0.740, 0.080, 0.060),
  (15, '药片', '蓝色', '长方体', 0.740, -0.060, 0.060),
  (16, '盒子', '绿色', '长方体', 0.330, 0.530, 0.240),
  (17, '桶', '黄色', '圆柱体', 0.350, -0.540, 0.240),
  (18, '篮子', '蓝色', '长方体', 0.780, 0.430, 0.280),
  (19, '篮子', '蓝色', '长方体', 0.780, -0.430, 0.280),
  (20, '棉球', '白色', '球体', 0.310, 0.500, 0.050),
  (21, '口服液', '棕色', '圆柱体', 0.360, 0.570, 0.060),
  (22, '药片', '粉色', '长方体', 0.780, -0.430, 0.060),
 ]),
 'zh_shoushi': ("blind set 37: 首饰工作台 (Chinese values). Front row 5 珍珠 白/白/粉/白/黑; row 2 手镯 大绿 6 / 小绿 7 / 小银 8, 黑放大镜 9; "
   "row 3 胸针 红 10 / 金 11 / 红 12, 银项链 13; back row 灰锉刀 14. TWO BLACK 托盘 on the right at the same y, front (15) and back "
   "(16, holding a 银手镯 21); 白碗 front left (17) holding a 白珍珠 19 and a 红胸针 20; 绿盒子 back left (18).", [
  (1, '珍珠', '白色', '球体', 0.290, 0.240, 0.040),
  (2, '珍珠', '白色', '球体', 0.290, 0.120, 0.040),
  (3, '珍珠', '粉色', '球体', 0.290, 0.000, 0.040),
  (4, '珍珠', '白色', '球体', 0.290, -0.120, 0.040),
  (5, '珍珠', '黑色', '球体', 0.290, -0.240, 0.040),
  (6, '手镯', '绿色', '圆环', 0.440, 0.240, 0.100),
  (7, '手镯', '绿色', '圆环', 0.440, 0.100, 0.070),
  (8, '手镯', '银色', '圆环', 0.440, -0.040, 0.070),
  (9, '放大镜', '黑色', '圆柱体', 0.440, -0.200, 0.120),
  (10, '胸针', '红色', '长方体', 0.590, 0.220, 0.050),
  (11, '胸针', '金色', '长方体', 0.590, 0.080, 0.050),
  (12, '胸针', '红色', '长方体', 0.590, -0.060, 0.050),
  (13, '项链', '银色', '长方体', 0.590, -0.220, 0.150),
  (14, '锉刀', '灰色', '长方体', 0.730, 0.080, 0.160),
  (15, '托盘', '黑色', '长方体', 0.330, -0.500, 0.260),
  (16, '托盘', '黑色', '长方体', 0.750, -0.500, 0.260),
  (17, '碗', '白色', '圆柱体', 0.340, 0.500, 0.200),
  (18, '盒子', '绿色', '长方体', 0.760, 0.420, 0.240),
  (19, '珍珠', '白色', '球体', 0.320, 0.480, 0.040),
  (20, '胸针', '红色', '长方体', 0.370, 0.530, 0.050),
  (21, '手镯', '银色', '圆环', 0.750, -0.500, 0.070),
 ]),
}

def write():
    os.makedirs(OUT, exist_ok=True)
    for key, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', '<!-- %s -->' % comment, '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, sz) in objs:
            z = 0.650 if n in CONT else 0.625 + sz / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z, sz))
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, key + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')
        print('wrote', key, len(objs))

if __name__ == '__main__':
    write()
