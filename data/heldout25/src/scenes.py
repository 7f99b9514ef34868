"""Hand-made scene tables for blind set 25 (engineer Y).

Each row: (id, name, color, shape, x, y, size[, role]); role "C" = container.
Loose objects get z = 0.625 + size/2, containers z = 0.650 (tools/make_scenes.py).
"""

SCENES = {
    # ---------------------------------------------------------------- en
    "pharmacy_counter": dict(
        note="pharmacy counter, crowded (17 loose). Front row 5 capsules red/red/white/blue/red; "
             "row 2 pillboxes big green 6 / small green 7 / small white 8, pacifiers pink 9 / blue 10; "
             "row 3 orange earplugs 11, 12, yellow sunscreen, green mouthwash, white balm; back row "
             "teethers yellow 16 / red 17. TWO WHITE BASKETS front left (18) and front right (19); "
             "blue tray back left (20) holding a white capsule 22 and a pink pacifier 23; grey bin "
             "back right (21).",
        rows=[
            (1, "capsule", "red", "cylinder", 0.290, 0.260, 0.030),
            (2, "capsule", "red", "cylinder", 0.290, 0.130, 0.030),
            (3, "capsule", "white", "cylinder", 0.290, 0.000, 0.030),
            (4, "capsule", "blue", "cylinder", 0.290, -0.130, 0.030),
            (5, "capsule", "red", "cylinder", 0.290, -0.260, 0.030),
            (6, "pillbox", "green", "box", 0.440, 0.250, 0.120),
            (7, "pillbox", "green", "box", 0.440, 0.110, 0.080),
            (8, "pillbox", "white", "box", 0.440, -0.030, 0.080),
            (9, "pacifier", "pink", "cylinder", 0.440, -0.170, 0.070),
            (10, "pacifier", "blue", "cylinder", 0.440, -0.300, 0.070),
            (11, "earplug", "orange", "cylinder", 0.590, 0.230, 0.030),
            (12, "earplug", "orange", "cylinder", 0.590, 0.120, 0.030),
            (13, "sunscreen", "yellow", "cylinder", 0.590, 0.000, 0.150),
            (14, "mouthwash", "green", "cylinder", 0.590, -0.170, 0.180),
            (15, "balm", "white", "cylinder", 0.590, -0.300, 0.050),
            (16, "teether", "yellow", "box", 0.730, 0.080, 0.080),
            (17, "teether", "red", "box", 0.730, -0.070, 0.080),
            (18, "basket", "white", "box", 0.350, 0.520, 0.260, "C"),
            (19, "basket", "white", "box", 0.350, -0.540, 0.260, "C"),
            (20, "tray", "blue", "box", 0.760, 0.420, 0.280, "C"),
            (21, "bin", "grey", "cylinder", 0.780, -0.420, 0.240, "C"),
            (22, "capsule", "white", "cylinder", 0.740, 0.400, 0.030),
            (23, "pacifier", "pink", "cylinder", 0.790, 0.460, 0.070),
        ]),
    "bakery_case": dict(
        note="bakery display case. Front row 4 macarons pink/green/pink/pink (even); row 2 donuts "
             "big brown 5 / small brown 6 / small pink 7, eclairs brown 8 / white 9; row 3 croissants "
             "big 10 / small 11 (yellow), red tart, brown brownie, white loaf. TWO WHITE BOXES at the "
             "back, left (15) and right (16); silver tray front left (17) holding a small pink donut "
             "19 and a pink macaron 20; brown basket front right (18).",
        rows=[
            (1, "macaron", "pink", "cylinder", 0.300, 0.210, 0.045),
            (2, "macaron", "green", "cylinder", 0.300, 0.070, 0.045),
            (3, "macaron", "pink", "cylinder", 0.300, -0.070, 0.045),
            (4, "macaron", "pink", "cylinder", 0.300, -0.210, 0.045),
            (5, "donut", "brown", "cylinder", 0.450, 0.250, 0.110),
            (6, "donut", "brown", "cylinder", 0.450, 0.110, 0.075),
            (7, "donut", "pink", "cylinder", 0.450, -0.030, 0.075),
            (8, "eclair", "brown", "box", 0.450, -0.180, 0.140),
            (9, "eclair", "white", "box", 0.450, -0.320, 0.140),
            (10, "croissant", "yellow", "box", 0.600, 0.220, 0.150),
            (11, "croissant", "yellow", "box", 0.600, 0.070, 0.100),
            (12, "tart", "red", "cylinder", 0.600, -0.080, 0.090),
            (13, "brownie", "brown", "box", 0.600, -0.220, 0.080),
            (14, "loaf", "white", "box", 0.610, -0.370, 0.180),
            (15, "box", "white", "box", 0.785, 0.420, 0.240, "C"),
            (16, "box", "white", "box", 0.785, -0.420, 0.240, "C"),
            (17, "tray", "silver", "box", 0.340, 0.520, 0.280, "C"),
            (18, "basket", "brown", "box", 0.350, -0.520, 0.260, "C"),
            (19, "donut", "pink", "cylinder", 0.320, 0.500, 0.075),
            (20, "macaron", "pink", "cylinder", 0.370, 0.550, 0.045),
        ]),
    "potting_bench": dict(
        note="garden potting bench. Front row 4 pebbles grey/white/grey/grey + brown dibber; row 2 "
             "cacti big 6 / small 7 (green), succulents green 8 / purple 9, brown twine; row 3 green "
             "fern, red shears, red rake. Red bucket front left (14); TWO BLACK TRAYS on the right at "
             "the same y, front (15) and back (16); brown basket back left (17) holding a purple "
             "succulent 18 and a grey pebble 19.",
        rows=[
            (1, "pebble", "grey", "sphere", 0.310, 0.240, 0.040),
            (2, "pebble", "white", "sphere", 0.310, 0.120, 0.040),
            (3, "pebble", "grey", "sphere", 0.310, 0.000, 0.040),
            (4, "pebble", "grey", "sphere", 0.310, -0.120, 0.040),
            (5, "dibber", "brown", "cylinder", 0.310, -0.260, 0.150),
            (6, "cactus", "green", "cylinder", 0.460, 0.260, 0.140),
            (7, "cactus", "green", "cylinder", 0.460, 0.110, 0.090),
            (8, "succulent", "green", "cylinder", 0.460, -0.030, 0.080),
            (9, "succulent", "purple", "cylinder", 0.460, -0.170, 0.080),
            (10, "twine", "brown", "cylinder", 0.460, -0.310, 0.070),
            (11, "fern", "green", "cylinder", 0.620, 0.200, 0.200),
            (12, "shears", "red", "box", 0.620, 0.000, 0.180),
            (13, "rake", "red", "box", 0.620, -0.220, 0.220),
            (14, "bucket", "red", "cylinder", 0.340, 0.520, 0.240, "C"),
            (15, "tray", "black", "box", 0.350, -0.520, 0.280, "C"),
            (16, "tray", "black", "box", 0.770, -0.520, 0.280, "C"),
            (17, "basket", "brown", "box", 0.770, 0.420, 0.260, "C"),
            (18, "succulent", "purple", "cylinder", 0.750, 0.400, 0.080),
            (19, "pebble", "grey", "sphere", 0.800, 0.450, 0.040),
        ]),
    # ---------------------------------------------------------------- zh
    "zh_zhenxian": dict(
        note="针线盒 (Chinese values). 前排顶针 银/金/金/银/银; 第二排线轴 大红 6 / 小红 7 / 小白 8, "
             "划粉 白 9 / 蓝 10; 第三排拉链 黑 11 / 红 12, 红针插 13, 黄软尺 14. TWO BLUE 盒子 on "
             "the left at the same y, front (15, holding a 小红线轴 19 and a 银顶针 20) and back "
             "(16); 白托盘 front right (17); 黄篮子 back right (18).",
        rows=[
            (1, "顶针", "银色", "圆柱体", 0.300, 0.240, 0.030),
            (2, "顶针", "金色", "圆柱体", 0.300, 0.120, 0.030),
            (3, "顶针", "金色", "圆柱体", 0.300, 0.000, 0.030),
            (4, "顶针", "银色", "圆柱体", 0.300, -0.120, 0.030),
            (5, "顶针", "银色", "圆柱体", 0.300, -0.240, 0.030),
            (6, "线轴", "红色", "圆柱体", 0.450, 0.250, 0.090),
            (7, "线轴", "红色", "圆柱体", 0.450, 0.110, 0.060),
            (8, "线轴", "白色", "圆柱体", 0.450, -0.030, 0.060),
            (9, "划粉", "白色", "长方体", 0.450, -0.170, 0.050),
            (10, "划粉", "蓝色", "长方体", 0.450, -0.300, 0.050),
            (11, "拉链", "黑色", "长方体", 0.600, 0.220, 0.150),
            (12, "拉链", "红色", "长方体", 0.600, 0.060, 0.150),
            (13, "针插", "红色", "球体", 0.600, -0.100, 0.090),
            (14, "软尺", "黄色", "圆柱体", 0.600, -0.250, 0.120),
            (15, "盒子", "蓝色", "长方体", 0.340, 0.520, 0.240, "C"),
            (16, "盒子", "蓝色", "长方体", 0.770, 0.520, 0.240, "C"),
            (17, "托盘", "白色", "长方体", 0.350, -0.530, 0.280, "C"),
            (18, "篮子", "黄色", "长方体", 0.770, -0.440, 0.260, "C"),
            (19, "线轴", "红色", "圆柱体", 0.320, 0.500, 0.060),
            (20, "顶针", "银色", "圆柱体", 0.370, 0.550, 0.030),
        ]),
    "zh_gaodian": dict(
        note="糕点柜 (Chinese values). 前排马卡龙 粉/粉/绿/粉/黄; 第二排泡芙 大黄 6 / 小黄 7 / 小棕 8, "
             "麻花 棕 9 / 黄 10; 第三排蛋黄酥 ×3 (黄), 棕桃酥 14, 白吐司 15. TWO YELLOW 篮子 in front, "
             "left (16) and right (17); 银托盘 back left (18) holding a 小棕泡芙 20 and a 粉马卡龙 21; "
             "白盒子 back right (19).",
        rows=[
            (1, "马卡龙", "粉色", "圆柱体", 0.290, 0.240, 0.045),
            (2, "马卡龙", "粉色", "圆柱体", 0.290, 0.120, 0.045),
            (3, "马卡龙", "绿色", "圆柱体", 0.290, 0.000, 0.045),
            (4, "马卡龙", "粉色", "圆柱体", 0.290, -0.120, 0.045),
            (5, "马卡龙", "黄色", "圆柱体", 0.290, -0.240, 0.045),
            (6, "泡芙", "黄色", "球体", 0.440, 0.250, 0.090),
            (7, "泡芙", "黄色", "球体", 0.440, 0.110, 0.060),
            (8, "泡芙", "棕色", "球体", 0.440, -0.030, 0.060),
            (9, "麻花", "棕色", "长方体", 0.440, -0.180, 0.130),
            (10, "麻花", "黄色", "长方体", 0.440, -0.330, 0.130),
            (11, "蛋黄酥", "黄色", "圆柱体", 0.590, 0.200, 0.060),
            (12, "蛋黄酥", "黄色", "圆柱体", 0.590, 0.070, 0.060),
            (13, "蛋黄酥", "黄色", "圆柱体", 0.590, -0.060, 0.060),
            (14, "桃酥", "棕色", "圆柱体", 0.590, -0.200, 0.080),
            (15, "吐司", "白色", "长方体", 0.600, -0.370, 0.180),
            (16, "篮子", "黄色", "长方体", 0.350, 0.530, 0.260, "C"),
            (17, "篮子", "黄色", "长方体", 0.350, -0.530, 0.260, "C"),
            (18, "托盘", "银色", "长方体", 0.770, 0.420, 0.280, "C"),
            (19, "盒子", "白色", "长方体", 0.790, -0.410, 0.240, "C"),
            (20, "泡芙", "棕色", "球体", 0.750, 0.400, 0.060),
            (21, "马卡龙", "粉色", "圆柱体", 0.800, 0.450, 0.045),
        ]),
}
