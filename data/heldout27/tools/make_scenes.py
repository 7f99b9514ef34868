"""Write the five maps of blind set 27 (objects z = 0.625 + size/2, containers z = 0.650)."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONT = {"tray", "basket", "box", "bowl", "bin", "bucket", "托盘", "篮子", "盒子", "碗", "桶"}

# (id, name, color, shape, x, y, size)
SCENES = {
 "buffet_line": ("hotel breakfast buffet, crowded (15 loose). Front row 5 yogurts pink/white/pink/white/yellow; "
   "row 2 sausages big brown 6 / small brown 7 / small red 8, yellow pancake, yellow butter; row 3 brown croissants 11, 12, "
   "red jam, an orange, an orange danish. TWO SILVER TRAYS front left (16) and back right (18); brown basket front right (17) "
   "holding croissants 20, 21; white bowl back left (19) holding a white yogurt 22.", [
  (1, "yogurt", "pink", "cylinder", 0.290, 0.280, 0.070),
  (2, "yogurt", "white", "cylinder", 0.290, 0.150, 0.070),
  (3, "yogurt", "pink", "cylinder", 0.290, 0.020, 0.070),
  (4, "yogurt", "white", "cylinder", 0.290, -0.110, 0.070),
  (5, "yogurt", "yellow", "cylinder", 0.290, -0.240, 0.070),
  (6, "sausage", "brown", "cylinder", 0.440, 0.270, 0.140),
  (7, "sausage", "brown", "cylinder", 0.440, 0.130, 0.085),
  (8, "sausage", "red", "cylinder", 0.440, -0.010, 0.085),
  (9, "pancake", "yellow", "cylinder", 0.440, -0.160, 0.150),
  (10, "butter", "yellow", "box", 0.440, -0.300, 0.050),
  (11, "croissant", "brown", "box", 0.600, 0.240, 0.120),
  (12, "croissant", "brown", "box", 0.600, 0.100, 0.120),
  (13, "jam", "red", "cylinder", 0.600, -0.040, 0.060),
  (14, "orange", "orange", "sphere", 0.600, -0.180, 0.080),
  (15, "danish", "orange", "box", 0.600, -0.310, 0.100),
  (16, "tray", "silver", "box", 0.340, 0.540, 0.300),
  (17, "basket", "brown", "box", 0.350, -0.550, 0.280),
  (18, "tray", "silver", "box", 0.780, -0.420, 0.300),
  (19, "bowl", "white", "cylinder", 0.800, 0.415, 0.220),
  (20, "croissant", "brown", "box", 0.330, -0.520, 0.120),
  (21, "croissant", "brown", "box", 0.390, -0.590, 0.120),
  (22, "yogurt", "white", "cylinder", 0.805, 0.430, 0.070),
 ]),
 "bio_bench": ("biology lab bench. Front row 4 cuvettes purple/white/purple/purple (even); row 2 pipettes big orange 5 / "
   "small orange 6 / small white 7, blue scraper; row 3 white slides 9, 10, blue slide 11, green spreader. TWO WHITE BOXES "
   "on the right, front (13) and back (14); orange bucket front left (15); grey tray back left (16) holding a white slide 17 "
   "and a purple cuvette 18.", [
  (1, "cuvette", "purple", "box", 0.290, 0.270, 0.045),
  (2, "cuvette", "white", "box", 0.290, 0.120, 0.045),
  (3, "cuvette", "purple", "box", 0.290, -0.030, 0.045),
  (4, "cuvette", "purple", "box", 0.290, -0.180, 0.045),
  (5, "pipette", "orange", "cylinder", 0.440, 0.280, 0.200),
  (6, "pipette", "orange", "cylinder", 0.440, 0.130, 0.120),
  (7, "pipette", "white", "cylinder", 0.440, -0.020, 0.120),
  (8, "scraper", "blue", "box", 0.440, -0.180, 0.130),
  (9, "slide", "white", "box", 0.600, 0.230, 0.075),
  (10, "slide", "white", "box", 0.600, 0.090, 0.075),
  (11, "slide", "blue", "box", 0.600, -0.050, 0.075),
  (12, "spreader", "green", "box", 0.600, -0.200, 0.110),
  (13, "box", "white", "box", 0.350, -0.500, 0.260),
  (14, "box", "white", "box", 0.770, -0.480, 0.260),
  (15, "bucket", "orange", "cylinder", 0.340, 0.520, 0.240),
  (16, "tray", "grey", "box", 0.780, 0.440, 0.300),
  (17, "slide", "white", "box", 0.760, 0.400, 0.075),
  (18, "cuvette", "purple", "box", 0.820, 0.480, 0.045),
 ]),
 "toy_shop": ("toy-shop shelf. Front row 5 marbles blue/blue/green/red/blue; row 2 dinosaurs big green 6 / small green 7 / "
   "small orange 8, blue spinner; row 3 brown puppet, red puppet, red train, yellow rattle. TWO BLUE BASKETS front left (14) "
   "and front right (15); red box back centre (16) holding a small green dinosaur 18; yellow bucket back right (17) holding "
   "a blue marble 19 and a green marble 20.", [
  (1, "marble", "blue", "sphere", 0.300, 0.260, 0.030),
  (2, "marble", "blue", "sphere", 0.300, 0.130, 0.030),
  (3, "marble", "green", "sphere", 0.300, 0.000, 0.030),
  (4, "marble", "red", "sphere", 0.300, -0.130, 0.030),
  (5, "marble", "blue", "sphere", 0.300, -0.260, 0.030),
  (6, "dinosaur", "green", "box", 0.450, 0.250, 0.200),
  (7, "dinosaur", "green", "box", 0.450, 0.090, 0.120),
  (8, "dinosaur", "orange", "box", 0.450, -0.060, 0.120),
  (9, "spinner", "blue", "cylinder", 0.450, -0.210, 0.070),
  (10, "puppet", "brown", "box", 0.610, 0.230, 0.180),
  (11, "puppet", "red", "box", 0.610, 0.070, 0.180),
  (12, "train", "red", "box", 0.610, -0.090, 0.200),
  (13, "rattle", "yellow", "cylinder", 0.610, -0.240, 0.110),
  (14, "basket", "blue", "box", 0.340, 0.530, 0.280),
  (15, "basket", "blue", "box", 0.340, -0.530, 0.280),
  (16, "box", "red", "box", 0.830, 0.020, 0.240),
  (17, "bucket", "yellow", "cylinder", 0.790, -0.440, 0.220),
  (18, "dinosaur", "green", "box", 0.840, 0.000, 0.120),
  (19, "marble", "blue", "sphere", 0.780, -0.420, 0.030),
  (20, "marble", "green", "sphere", 0.810, -0.460, 0.030),
 ]),
 "zh_zaocha": ("酒店早餐自助 (Chinese values). Front row 5 烧卖 黄/黄/橙/黄/橙; row 2 油条 大黄 6 / 小黄 7 / 小棕 8, 白萝卜糕; "
   "row 3 虾饺 白/白/粉, 棕春卷. TWO WHITE 碗 on the left, front (14) and back (16); 红托盘 front right (15) holding a "
   "黄烧卖 18 and a 白虾饺 19; 棕篮子 back right (17) holding a small yellow 油条 20.", [
  (1, "烧卖", "黄色", "圆柱体", 0.300, 0.260, 0.050),
  (2, "烧卖", "黄色", "圆柱体", 0.300, 0.130, 0.050),
  (3, "烧卖", "橙色", "圆柱体", 0.300, 0.000, 0.050),
  (4, "烧卖", "黄色", "圆柱体", 0.300, -0.130, 0.050),
  (5, "烧卖", "橙色", "圆柱体", 0.300, -0.260, 0.050),
  (6, "油条", "黄色", "长方体", 0.450, 0.260, 0.220),
  (7, "油条", "黄色", "长方体", 0.450, 0.080, 0.140),
  (8, "油条", "棕色", "长方体", 0.450, -0.080, 0.140),
  (9, "萝卜糕", "白色", "长方体", 0.450, -0.230, 0.090),
  (10, "虾饺", "白色", "圆柱体", 0.610, 0.210, 0.055),
  (11, "虾饺", "白色", "圆柱体", 0.610, 0.070, 0.055),
  (12, "虾饺", "粉色", "圆柱体", 0.610, -0.070, 0.055),
  (13, "春卷", "棕色", "圆柱体", 0.610, -0.220, 0.120),
  (14, "碗", "白色", "圆柱体", 0.340, 0.530, 0.220),
  (15, "托盘", "红色", "长方体", 0.350, -0.540, 0.300),
  (16, "碗", "白色", "圆柱体", 0.790, 0.440, 0.220),
  (17, "篮子", "棕色", "长方体", 0.800, -0.445, 0.280),
  (18, "烧卖", "黄色", "圆柱体", 0.330, -0.510, 0.050),
  (19, "虾饺", "白色", "圆柱体", 0.380, -0.570, 0.055),
  (20, "油条", "黄色", "长方体", 0.790, -0.430, 0.140),
 ]),
 "zh_chongwu": ("宠物店柜台 (Chinese values). Front row 4 铃铛 黄/银/黄/黄 (even); row 2 项圈 大红 5 / 小红 6 / 小蓝 7, 绿逗猫棒; "
   "row 3 罐头 银/银, 白咬胶, 黄鱼食. THREE 篮子: TWO GREEN front left (13) and front right (14), yellow at the back (15); "
   "灰桶 back right (16) holding a 黄铃铛 17 and a 白咬胶 18.", [
  (1, "铃铛", "黄色", "球体", 0.300, 0.270, 0.040),
  (2, "铃铛", "银色", "球体", 0.300, 0.120, 0.040),
  (3, "铃铛", "黄色", "球体", 0.300, -0.030, 0.040),
  (4, "铃铛", "黄色", "球体", 0.300, -0.180, 0.040),
  (5, "项圈", "红色", "圆环", 0.450, 0.260, 0.160),
  (6, "项圈", "红色", "圆环", 0.450, 0.100, 0.100),
  (7, "项圈", "蓝色", "圆环", 0.450, -0.050, 0.100),
  (8, "逗猫棒", "绿色", "长条", 0.450, -0.210, 0.220),
  (9, "罐头", "银色", "圆柱体", 0.610, 0.220, 0.080),
  (10, "罐头", "银色", "圆柱体", 0.610, 0.080, 0.080),
  (11, "咬胶", "白色", "长方体", 0.610, -0.060, 0.100),
  (12, "鱼食", "黄色", "圆柱体", 0.610, -0.200, 0.090),
  (13, "篮子", "绿色", "长方体", 0.340, 0.530, 0.280),
  (14, "篮子", "绿色", "长方体", 0.350, -0.520, 0.280),
  (15, "篮子", "黄色", "长方体", 0.820, 0.030, 0.260),
  (16, "桶", "灰色", "圆柱体", 0.780, -0.450, 0.220),
  (17, "铃铛", "黄色", "球体", 0.770, -0.430, 0.040),
  (18, "咬胶", "白色", "长方体", 0.800, -0.470, 0.100),
 ]),
}

def z(name, size):
    return 0.650 if name in CONT else 0.625 + size / 2

def main():
    os.makedirs(OUT, exist_ok=True)
    for key, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 "<!-- blind set 27: %s -->" % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, sz) in objs:
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z(n, sz), sz))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, key + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")

if __name__ == "__main__":
    main()
