"""Blind set 41 (engineer AO): the five scenes, typed by hand.

Each object: (id, name, color, shape, x, y, size).  z is computed when the XML is written:
objects z = 0.625 + size/2, containers z = 0.650.
"""

CONTAINER_NAMES = {"bin", "tray", "box", "basket", "bowl", "bucket",
                   "垃圾桶", "托盘", "盒子", "篮子", "碗", "桶"}

SCENES = {
    # ------------------------------------------------------------------ florist (en)
    "florist_bench": dict(values="en", note=(
        "florist's work bench, crowded (15 loose). Front row 5 carnations red/pink/red/white/red "
        "(one size); row 2 peonies big pink 6 / small pink 7 / small white 8, white lily 9, yellow "
        "sunflower 10; row 3 orchids purple 11, 12, daisies yellow 13 / white 14, green foam 15. "
        "THREE GREEN BUCKETS in a line at the back, left (16, holding a white lily 21), middle (17) "
        "and right (18); white box front left (19, empty); brown basket front right (20) holding a "
        "red carnation 22 and a yellow daisy 23."), objects=[
        (1, "carnation", "red", "cylinder", 0.300, 0.250, 0.140),
        (2, "carnation", "pink", "cylinder", 0.300, 0.125, 0.140),
        (3, "carnation", "red", "cylinder", 0.300, 0.000, 0.140),
        (4, "carnation", "white", "cylinder", 0.300, -0.125, 0.140),
        (5, "carnation", "red", "cylinder", 0.300, -0.250, 0.140),
        (6, "peony", "pink", "sphere", 0.450, 0.250, 0.150),
        (7, "peony", "pink", "sphere", 0.450, 0.110, 0.095),
        (8, "peony", "white", "sphere", 0.450, -0.030, 0.095),
        (9, "lily", "white", "cylinder", 0.450, -0.170, 0.170),
        (10, "sunflower", "yellow", "cylinder", 0.450, -0.320, 0.200),
        (11, "orchid", "purple", "cylinder", 0.600, 0.230, 0.120),
        (12, "orchid", "purple", "cylinder", 0.600, 0.090, 0.120),
        (13, "daisy", "yellow", "cylinder", 0.600, -0.050, 0.070),
        (14, "daisy", "white", "cylinder", 0.600, -0.180, 0.070),
        (15, "foam", "green", "box", 0.600, -0.320, 0.110),
        (16, "bucket", "green", "cylinder", 0.790, 0.350, 0.260),
        (17, "bucket", "green", "cylinder", 0.790, 0.000, 0.260),
        (18, "bucket", "green", "cylinder", 0.790, -0.350, 0.260),
        (19, "box", "white", "box", 0.330, 0.540, 0.260),
        (20, "basket", "brown", "box", 0.365, -0.560, 0.300),
        (21, "lily", "white", "cylinder", 0.770, 0.330, 0.170),
        (22, "carnation", "red", "cylinder", 0.320, -0.540, 0.140),
        (23, "daisy", "yellow", "cylinder", 0.370, -0.590, 0.070),
    ]),
    # ------------------------------------------------------------ electronics (en)
    "circuit_bench": dict(values="en", note=(
        "electronics repair bench. Front row 4 LEDs red/green/red/yellow (one size, even); row 2 "
        "knobs big black 5 / small black 6 / small silver 7, black buzzer 8, red switch 9; row 3 "
        "silver motors big 10 / small 11 / small 12, blue spudger 13; row 4 sensors green 14 / "
        "blue 15. TWO BLACK BOXES at the front, left (16) and right (17), same x; blue tray back "
        "left (18) holding a red LED 20 and a small black knob 21; white bin back right (19, "
        "empty)."), objects=[
        (1, "led", "red", "cylinder", 0.290, 0.210, 0.040),
        (2, "led", "green", "cylinder", 0.290, 0.070, 0.040),
        (3, "led", "red", "cylinder", 0.290, -0.070, 0.040),
        (4, "led", "yellow", "cylinder", 0.290, -0.210, 0.040),
        (5, "knob", "black", "cylinder", 0.440, 0.260, 0.070),
        (6, "knob", "black", "cylinder", 0.440, 0.130, 0.045),
        (7, "knob", "silver", "cylinder", 0.440, 0.000, 0.045),
        (8, "buzzer", "black", "cylinder", 0.440, -0.130, 0.060),
        (9, "switch", "red", "box", 0.440, -0.260, 0.050),
        (10, "motor", "silver", "cylinder", 0.590, 0.230, 0.120),
        (11, "motor", "silver", "cylinder", 0.590, 0.090, 0.080),
        (12, "motor", "silver", "cylinder", 0.590, -0.050, 0.080),
        (13, "spudger", "blue", "box", 0.590, -0.210, 0.150),
        (14, "sensor", "green", "box", 0.730, 0.080, 0.050),
        (15, "sensor", "blue", "box", 0.730, -0.070, 0.050),
        (16, "box", "black", "box", 0.345, 0.532, 0.260),
        (17, "box", "black", "box", 0.345, -0.532, 0.260),
        (18, "tray", "blue", "box", 0.770, 0.470, 0.300),
        (19, "bin", "white", "cylinder", 0.770, -0.480, 0.260),
        (20, "led", "red", "cylinder", 0.750, 0.440, 0.040),
        (21, "knob", "black", "cylinder", 0.800, 0.500, 0.045),
    ]),
    # ------------------------------------------------------------ ice cream (en)
    "sundae_counter": dict(values="en", note=(
        "ice-cream parlour topping counter. Front row 5 gummies red/orange/green/orange/yellow "
        "(one size); row 2 waffles big brown 6 / small brown 7, wafers pink 8 / white 9, an orange "
        "10; row 3 bananas yellow 11 / green 12, marshmallows white 13 / pink 14, silver ladle 15; "
        "row 4 red cherries 16, 17. White bowl front left (18) holding an orange gummy 22 and a red "
        "cherry 23; orange tray front right (19, empty); pink bowl back left (20, empty); brown "
        "box back right (21) holding a small brown waffle 24."), objects=[
        (1, "gummy", "red", "sphere", 0.300, 0.260, 0.030),
        (2, "gummy", "orange", "sphere", 0.300, 0.130, 0.030),
        (3, "gummy", "green", "sphere", 0.300, 0.000, 0.030),
        (4, "gummy", "orange", "sphere", 0.300, -0.130, 0.030),
        (5, "gummy", "yellow", "sphere", 0.300, -0.260, 0.030),
        (6, "waffle", "brown", "box", 0.450, 0.240, 0.160),
        (7, "waffle", "brown", "box", 0.450, 0.090, 0.100),
        (8, "wafer", "pink", "box", 0.450, -0.050, 0.080),
        (9, "wafer", "white", "box", 0.450, -0.180, 0.080),
        (10, "orange", "orange", "sphere", 0.450, -0.310, 0.075),
        (11, "banana", "yellow", "cylinder", 0.600, 0.220, 0.180),
        (12, "banana", "green", "cylinder", 0.600, 0.060, 0.180),
        (13, "marshmallow", "white", "cylinder", 0.600, -0.090, 0.040),
        (14, "marshmallow", "pink", "cylinder", 0.600, -0.200, 0.040),
        (15, "ladle", "silver", "box", 0.600, -0.340, 0.200),
        (16, "cherry", "red", "sphere", 0.740, 0.100, 0.030),
        (17, "cherry", "red", "sphere", 0.740, -0.040, 0.030),
        (18, "bowl", "white", "cylinder", 0.330, 0.530, 0.220),
        (19, "tray", "orange", "box", 0.340, -0.540, 0.300),
        (20, "bowl", "pink", "cylinder", 0.780, 0.460, 0.220),
        (21, "box", "brown", "box", 0.790, -0.460, 0.260),
        (22, "gummy", "orange", "sphere", 0.310, 0.510, 0.030),
        (23, "cherry", "red", "sphere", 0.350, 0.560, 0.030),
        (24, "waffle", "brown", "box", 0.770, -0.450, 0.100),
    ]),
    # ------------------------------------------------------- kindergarten snacks (zh)
    "zh_dianxinzhuo": dict(values="zh", note=(
        "幼儿园点心桌 (Chinese values), crowded (18 loose). Front row 5 圣女果 红/黄/红/红/黄 (one "
        "size); row 2 米饼 大白 6 / 小白 7 / 小黄 8, 水杯 蓝 9 / 绿 10; row 3 奶片 白 11 / 白 12 / 粉 13, "
        "黄围嘴 14; row 4 果泥 绿 15 / 橙 16, 橘子 橙 17 / 绿 18. 蓝篮子 front left (19) holding a 红圣女果 "
        "23 and a 白奶片 24; 白盒子 front right (20, empty); TWO 黄碗 at the back, left (21, empty) and "
        "right (22, empty)."), objects=[
        (1, "圣女果", "红色", "球体", 0.300, 0.240, 0.035),
        (2, "圣女果", "黄色", "球体", 0.300, 0.120, 0.035),
        (3, "圣女果", "红色", "球体", 0.300, 0.000, 0.035),
        (4, "圣女果", "红色", "球体", 0.300, -0.120, 0.035),
        (5, "圣女果", "黄色", "球体", 0.300, -0.240, 0.035),
        (6, "米饼", "白色", "圆柱体", 0.450, 0.250, 0.090),
        (7, "米饼", "白色", "圆柱体", 0.450, 0.120, 0.060),
        (8, "米饼", "黄色", "圆柱体", 0.450, -0.010, 0.060),
        (9, "水杯", "蓝色", "圆柱体", 0.450, -0.150, 0.100),
        (10, "水杯", "绿色", "圆柱体", 0.450, -0.290, 0.100),
        (11, "奶片", "白色", "圆柱体", 0.600, 0.210, 0.030),
        (12, "奶片", "白色", "圆柱体", 0.600, 0.080, 0.030),
        (13, "奶片", "粉色", "圆柱体", 0.600, -0.050, 0.030),
        (14, "围嘴", "黄色", "其他", 0.600, -0.200, 0.180),
        (15, "果泥", "绿色", "长方体", 0.740, 0.120, 0.090),
        (16, "果泥", "橙色", "长方体", 0.740, -0.030, 0.090),
        (17, "橘子", "橙色", "球体", 0.740, -0.180, 0.070),
        (18, "橘子", "绿色", "球体", 0.740, -0.310, 0.070),
        (19, "篮子", "蓝色", "长方体", 0.320, 0.520, 0.300),
        (20, "盒子", "白色", "长方体", 0.330, -0.530, 0.260),
        (21, "碗", "黄色", "圆柱体", 0.800, 0.420, 0.240),
        (22, "碗", "黄色", "圆柱体", 0.800, -0.460, 0.240),
        (23, "圣女果", "红色", "球体", 0.300, 0.490, 0.035),
        (24, "奶片", "白色", "圆柱体", 0.350, 0.560, 0.030),
    ]),
    # ---------------------------------------------------------- electronics (zh)
    "zh_weixiutai": dict(values="zh", note=(
        "电子维修台 (Chinese values). Front row 4 电阻 棕/蓝/棕/棕 (one size, even); row 2 电路板 大绿 5 / "
        "小绿 6 / 小蓝 7, 插头 白 8 / 黑 9; row 3 灰排线 10, 银焊锡 11, 蓝吸锡器 12, 开关 黑 13 / 红 14. "
        "TWO 灰托盘 on the left, front (15, holding a 蓝电阻 19 and a 黑开关 20) and back (16, empty), "
        "same y; 黑盒子 front right (17, empty); 红桶 back right (18) holding a 小绿电路板 21."), objects=[
        (1, "电阻", "棕色", "圆柱体", 0.310, 0.225, 0.030),
        (2, "电阻", "蓝色", "圆柱体", 0.310, 0.075, 0.030),
        (3, "电阻", "棕色", "圆柱体", 0.310, -0.075, 0.030),
        (4, "电阻", "棕色", "圆柱体", 0.310, -0.225, 0.030),
        (5, "电路板", "绿色", "长方体", 0.460, 0.250, 0.160),
        (6, "电路板", "绿色", "长方体", 0.460, 0.090, 0.100),
        (7, "电路板", "蓝色", "长方体", 0.460, -0.060, 0.100),
        (8, "插头", "白色", "长方体", 0.460, -0.200, 0.060),
        (9, "插头", "黑色", "长方体", 0.460, -0.320, 0.060),
        (10, "排线", "灰色", "其他", 0.610, 0.230, 0.120),
        (11, "焊锡", "银色", "圆柱体", 0.610, 0.090, 0.060),
        (12, "吸锡器", "蓝色", "圆柱体", 0.610, -0.060, 0.180),
        (13, "开关", "黑色", "长方体", 0.610, -0.200, 0.040),
        (14, "开关", "红色", "长方体", 0.610, -0.310, 0.040),
        (15, "托盘", "灰色", "长方体", 0.330, 0.510, 0.300),
        (16, "托盘", "灰色", "长方体", 0.780, 0.510, 0.300),
        (17, "盒子", "黑色", "长方体", 0.340, -0.530, 0.260),
        (18, "桶", "红色", "圆柱体", 0.780, -0.470, 0.260),
        (19, "电阻", "蓝色", "圆柱体", 0.300, 0.480, 0.030),
        (20, "开关", "黑色", "长方体", 0.370, 0.540, 0.040),
        (21, "电路板", "绿色", "长方体", 0.770, -0.460, 0.100),
    ]),
}


def z_of(name, size):
    return 0.650 if name in CONTAINER_NAMES else 0.625 + size / 2


def objects(scene):
    return {o[0]: dict(id=o[0], name=o[1], color=o[2], shape=o[3], x=o[4], y=o[5], size=o[6],
                       z=z_of(o[1], o[6]), container=o[1] in CONTAINER_NAMES)
            for o in SCENES[scene]["objects"]}


def inside(scene):
    """id -> container id for objects within a container's footprint (dist < size/2)."""
    obs = objects(scene)
    res = {}
    for o in obs.values():
        if o["container"]:
            continue
        for c in obs.values():
            if c["container"] and ((o["x"] - c["x"]) ** 2 + (o["y"] - c["y"]) ** 2) ** 0.5 < c["size"] / 2:
                res[o["id"]] = c["id"]
    return res


def loose(scene):
    obs = objects(scene)
    ins = inside(scene)
    return {i for i, o in obs.items() if not o["container"] and i not in ins}
