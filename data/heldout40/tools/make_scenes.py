"""Writes the five maps of blind set 40 (objects at z = 0.625 + size/2, containers at z = 0.650)."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')

CONT = {'bucket', 'tray', 'bowl', 'box', 'basket', 'bin', '桶', '托盘', '碗', '盒子', '篮子', '垃圾桶'}

# (id, name, color, shape, x, y, size)
SCENES = {
 'bar_counter': ("cocktail-bar counter, crowded (17 loose). Front row 5 olives green/black/green/green/black; "
   "row 2 jiggers big silver 6 / small silver 7 / small black 8, brown muddler 9; row 3 red cherries 10, 11, "
   "green mint 12, silver corkscrew 13, silver strainer 14; back row coasters white 15 / black 16, an orange 17. "
   "TWO SILVER ICE BUCKETS front left (18, holding a green bottle 24) and front right (19, empty); black tray "
   "back left (20) holding a green olive 22 and a red cherry 23; white bowl back right (21, empty).", [
  (1, 'olive', 'green', 'sphere', 0.285, 0.250, 0.040),
  (2, 'olive', 'black', 'sphere', 0.285, 0.125, 0.040),
  (3, 'olive', 'green', 'sphere', 0.285, 0.000, 0.040),
  (4, 'olive', 'green', 'sphere', 0.285, -0.125, 0.040),
  (5, 'olive', 'black', 'sphere', 0.285, -0.250, 0.040),
  (6, 'jigger', 'silver', 'cylinder', 0.440, 0.230, 0.100),
  (7, 'jigger', 'silver', 'cylinder', 0.440, 0.090, 0.060),
  (8, 'jigger', 'black', 'cylinder', 0.440, -0.050, 0.060),
  (9, 'muddler', 'brown', 'cylinder', 0.440, -0.200, 0.200),
  (10, 'cherry', 'red', 'sphere', 0.590, 0.250, 0.040),
  (11, 'cherry', 'red', 'sphere', 0.590, 0.120, 0.040),
  (12, 'mint', 'green', 'box', 0.590, -0.010, 0.080),
  (13, 'corkscrew', 'silver', 'box', 0.590, -0.150, 0.120),
  (14, 'strainer', 'silver', 'cylinder', 0.590, -0.310, 0.150),
  (15, 'coaster', 'white', 'cylinder', 0.730, 0.080, 0.100),
  (16, 'coaster', 'black', 'cylinder', 0.730, -0.060, 0.100),
  (17, 'orange', 'orange', 'sphere', 0.730, -0.200, 0.080),
  (18, 'bucket', 'silver', 'cylinder', 0.340, 0.540, 0.220),
  (19, 'bucket', 'silver', 'cylinder', 0.330, -0.570, 0.220),
  (20, 'tray', 'black', 'box', 0.770, 0.420, 0.300),
  (21, 'bowl', 'white', 'cylinder', 0.780, -0.420, 0.240),
  (22, 'olive', 'green', 'sphere', 0.740, 0.390, 0.040),
  (23, 'cherry', 'red', 'sphere', 0.800, 0.460, 0.040),
  (24, 'bottle', 'green', 'cylinder', 0.350, 0.550, 0.300),
 ]),
 'parcel_counter': ("post-office parcel counter. Front row 4 postcards blue/white/blue/yellow; row 2 parcels big "
   "brown 5 / small brown 6 / small white 7, yellow mailer 8; row 3 white letters 9, 10, brown clipboard 11. "
   "TWO GREY TRAYS on the right at the same y, front (12) and back (13), both empty; brown box front left (14) "
   "holding a small white parcel 16; yellow basket back left (15) holding a white letter 17 and a yellow postcard 18.", [
  (1, 'postcard', 'blue', 'box', 0.300, 0.270, 0.150),
  (2, 'postcard', 'white', 'box', 0.300, 0.130, 0.150),
  (3, 'postcard', 'blue', 'box', 0.300, -0.010, 0.150),
  (4, 'postcard', 'yellow', 'box', 0.300, -0.150, 0.150),
  (5, 'parcel', 'brown', 'box', 0.450, 0.250, 0.220),
  (6, 'parcel', 'brown', 'box', 0.450, 0.060, 0.120),
  (7, 'parcel', 'white', 'box', 0.450, -0.100, 0.120),
  (8, 'mailer', 'yellow', 'box', 0.450, -0.260, 0.180),
  (9, 'letter', 'white', 'box', 0.610, 0.200, 0.110),
  (10, 'letter', 'white', 'box', 0.610, 0.060, 0.110),
  (11, 'clipboard', 'brown', 'box', 0.610, -0.100, 0.250),
  (12, 'tray', 'grey', 'box', 0.330, -0.520, 0.260),
  (13, 'tray', 'grey', 'box', 0.760, -0.520, 0.260),
  (14, 'box', 'brown', 'box', 0.360, 0.530, 0.260),
  (15, 'basket', 'yellow', 'box', 0.780, 0.420, 0.280),
  (16, 'parcel', 'white', 'box', 0.370, 0.540, 0.120),
  (17, 'letter', 'white', 'box', 0.760, 0.400, 0.110),
  (18, 'postcard', 'yellow', 'box', 0.800, 0.450, 0.150),
 ]),
 'bike_stand': ("bicycle-repair stand. Front row 5 tyre levers blue/blue/yellow/blue/yellow; row 2 cogs big black 6 / "
   "small black 7 / small silver 8, silver crank 9; row 3 silver spokes 10, 11, green oil 12, red taillight 13. "
   "Blue tray front left (14) holding a small silver cog 18 and a yellow lever 19; TWO BLACK BOXES at the back, "
   "left (15) and right (16), both empty; grey bucket front right (17, empty).", [
  (1, 'lever', 'blue', 'box', 0.300, 0.240, 0.120),
  (2, 'lever', 'blue', 'box', 0.300, 0.110, 0.120),
  (3, 'lever', 'yellow', 'box', 0.300, -0.020, 0.120),
  (4, 'lever', 'blue', 'box', 0.300, -0.150, 0.120),
  (5, 'lever', 'yellow', 'box', 0.300, -0.280, 0.120),
  (6, 'cog', 'black', 'cylinder', 0.450, 0.230, 0.120),
  (7, 'cog', 'black', 'cylinder', 0.450, 0.080, 0.070),
  (8, 'cog', 'silver', 'cylinder', 0.450, -0.060, 0.070),
  (9, 'crank', 'silver', 'box', 0.450, -0.220, 0.170),
  (10, 'spoke', 'silver', 'cylinder', 0.600, 0.250, 0.250),
  (11, 'spoke', 'silver', 'cylinder', 0.600, 0.150, 0.250),
  (12, 'oil', 'green', 'cylinder', 0.600, 0.000, 0.150),
  (13, 'taillight', 'red', 'box', 0.600, -0.150, 0.080),
  (14, 'tray', 'blue', 'box', 0.350, 0.530, 0.260),
  (15, 'box', 'black', 'box', 0.770, 0.380, 0.260),
  (16, 'box', 'black', 'box', 0.770, -0.380, 0.260),
  (17, 'bucket', 'grey', 'cylinder', 0.340, -0.540, 0.240),
  (18, 'cog', 'silver', 'cylinder', 0.340, 0.520, 0.070),
  (19, 'lever', 'yellow', 'box', 0.370, 0.560, 0.120),
 ]),
 'zh_jiuba': ("酒吧吧台 (Chinese values). Front row 5 吸管 红/红/白/红/白; row 2 开瓶器 大银 6 / 小银 7 / 小黑 8, "
   "银量酒器 9; row 3 绿青柠 10, 11, 红樱桃 12, 绿薄荷 13, 橙色搅拌棒 14. 银桶 front right (15) holding a 绿酒瓶 19; "
   "TWO BLACK 托盘 at the back, left (16, empty) and right (17, holding a 白吸管 22); 白碗 front left (18) holding "
   "a 红樱桃 20 and a 绿青柠 21.", [
  (1, '吸管', '红色', '圆柱体', 0.300, 0.260, 0.180),
  (2, '吸管', '红色', '圆柱体', 0.300, 0.130, 0.180),
  (3, '吸管', '白色', '圆柱体', 0.300, 0.000, 0.180),
  (4, '吸管', '红色', '圆柱体', 0.300, -0.130, 0.180),
  (5, '吸管', '白色', '圆柱体', 0.300, -0.260, 0.180),
  (6, '开瓶器', '银色', '长方体', 0.450, 0.240, 0.140),
  (7, '开瓶器', '银色', '长方体', 0.450, 0.090, 0.080),
  (8, '开瓶器', '黑色', '长方体', 0.450, -0.060, 0.080),
  (9, '量酒器', '银色', '圆柱体', 0.450, -0.220, 0.080),
  (10, '青柠', '绿色', '球体', 0.600, 0.240, 0.060),
  (11, '青柠', '绿色', '球体', 0.600, 0.110, 0.060),
  (12, '樱桃', '红色', '球体', 0.600, -0.030, 0.040),
  (13, '薄荷', '绿色', '长方体', 0.600, -0.170, 0.070),
  (14, '搅拌棒', '橙色', '圆柱体', 0.600, -0.320, 0.180),
  (15, '桶', '银色', '圆柱体', 0.330, -0.565, 0.220),
  (16, '托盘', '黑色', '长方体', 0.765, 0.410, 0.280),
  (17, '托盘', '黑色', '长方体', 0.780, -0.380, 0.280),
  (18, '碗', '白色', '圆柱体', 0.350, 0.540, 0.220),
  (19, '酒瓶', '绿色', '圆柱体', 0.340, -0.555, 0.300),
  (20, '樱桃', '红色', '球体', 0.340, 0.530, 0.040),
  (21, '青柠', '绿色', '球体', 0.370, 0.560, 0.060),
  (22, '吸管', '白色', '圆柱体', 0.770, -0.370, 0.180),
 ]),
 'zh_zhuoyou': ("桌游之夜 (Chinese values). Front row 4 骨牌 白/黑/白/黑; row 2 卡牌 大红 5 / 小红 6 / 小蓝 7, 白计时器 8; "
   "row 3 代币 黄/黄/绿/黄, 棕计分板 13. TWO BLUE 碗 on the left at the same y, front (14, holding a 白骨牌 18) and "
   "back (15, holding a 黄代币 19 and a 绿代币 20); 棕盒子 front right (16, empty); 白托盘 back right (17) holding a "
   "小红卡牌 21.", [
  (1, '骨牌', '白色', '长方体', 0.300, 0.240, 0.050),
  (2, '骨牌', '黑色', '长方体', 0.300, 0.120, 0.050),
  (3, '骨牌', '白色', '长方体', 0.300, 0.000, 0.050),
  (4, '骨牌', '黑色', '长方体', 0.300, -0.120, 0.050),
  (5, '卡牌', '红色', '长方体', 0.450, 0.250, 0.120),
  (6, '卡牌', '红色', '长方体', 0.450, 0.100, 0.070),
  (7, '卡牌', '蓝色', '长方体', 0.450, -0.050, 0.070),
  (8, '计时器', '白色', '圆柱体', 0.450, -0.210, 0.090),
  (9, '代币', '黄色', '圆柱体', 0.600, 0.260, 0.040),
  (10, '代币', '黄色', '圆柱体', 0.600, 0.150, 0.040),
  (11, '代币', '绿色', '圆柱体', 0.600, 0.040, 0.040),
  (12, '代币', '黄色', '圆柱体', 0.600, -0.070, 0.040),
  (13, '计分板', '棕色', '长方体', 0.600, -0.240, 0.250),
  (14, '碗', '蓝色', '圆柱体', 0.340, 0.520, 0.220),
  (15, '碗', '蓝色', '圆柱体', 0.760, 0.520, 0.220),
  (16, '盒子', '棕色', '长方体', 0.350, -0.530, 0.260),
  (17, '托盘', '白色', '长方体', 0.780, -0.430, 0.300),
  (18, '骨牌', '白色', '长方体', 0.330, 0.510, 0.050),
  (19, '代币', '黄色', '圆柱体', 0.750, 0.530, 0.040),
  (20, '代币', '绿色', '圆柱体', 0.780, 0.500, 0.040),
  (21, '卡牌', '红色', '长方体', 0.770, -0.420, 0.070),
 ]),
}

def main():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 '<!-- blind set 40: %s -->' % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, s) in objs:
            z = 0.650 if n in CONT else 0.625 + s / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, sh, x, y, z, s))
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, name + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')
        print('wrote', name)

if __name__ == '__main__':
    main()
