"""Write the five blind-33 scenes (contracts §1). Objects at z = 0.625 + size/2, containers at 0.650."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"basket", "tray", "bin", "box", "bucket", "bowl",
              "篮子", "托盘", "垃圾桶", "盒子", "桶", "碗"}

# (id, name, color, shape, x, y, size)
SCENES = {
"pharmacy_counter": ("blind set 33: pharmacy counter (en, crowded, 15 loose). Front row 5 blisters "
  "silver/blue/silver/green/silver; row 2 creams big white 6 / small white 7 / small pink 8, blue sanitizer 9; "
  "row 3 tinctures brown 10 / brown 11 / green 12, black sling 13; back row pills blue 14 / white 15. "
  "Pink basket front left (16, empty); TWO BLUE TRAYS on the right, front (17) and back (18); "
  "white bin back left (19) holding a silver blister 20 and a small white cream 21.", [
  (1, "blister", "silver", "box", 0.290, 0.260, 0.070),
  (2, "blister", "blue", "box", 0.290, 0.130, 0.070),
  (3, "blister", "silver", "box", 0.290, 0.000, 0.070),
  (4, "blister", "green", "box", 0.290, -0.130, 0.070),
  (5, "blister", "silver", "box", 0.290, -0.260, 0.070),
  (6, "cream", "white", "cylinder", 0.440, 0.250, 0.120),
  (7, "cream", "white", "cylinder", 0.440, 0.110, 0.070),
  (8, "cream", "pink", "cylinder", 0.440, -0.030, 0.070),
  (9, "sanitizer", "blue", "cylinder", 0.440, -0.190, 0.180),
  (10, "tincture", "brown", "cylinder", 0.590, 0.210, 0.090),
  (11, "tincture", "brown", "cylinder", 0.590, 0.080, 0.090),
  (12, "tincture", "green", "cylinder", 0.590, -0.050, 0.090),
  (13, "sling", "black", "box", 0.590, -0.220, 0.240),
  (14, "pill", "blue", "sphere", 0.730, 0.060, 0.030),
  (15, "pill", "white", "sphere", 0.730, -0.080, 0.030),
  (16, "basket", "pink", "box", 0.330, 0.530, 0.240),
  (17, "tray", "blue", "box", 0.340, -0.530, 0.280),
  (18, "tray", "blue", "box", 0.770, -0.470, 0.280),
  (19, "bin", "white", "cylinder", 0.770, 0.440, 0.260),
  (20, "blister", "silver", "box", 0.745, 0.415, 0.070),
  (21, "cream", "white", "cylinder", 0.800, 0.470, 0.070),
]),
"railway_layout": ("blind set 33: model-railway table (en). Front row 4 wagons red/green/red/red (even: no "
  "middle wagon; middle red = 3); row 2 locomotives big black 5 / small black 6 / small green 7, red signal 8; "
  "row 3 figurines yellow 9 / blue 10 / yellow 11, green tree 12. TWO RED BOXES at the back, left (13) and "
  "right (14); green tray front right (15) holding a red wagon 16 and a blue figurine 17; grey bin front left (18).", [
  (1, "wagon", "red", "box", 0.300, 0.240, 0.090),
  (2, "wagon", "green", "box", 0.300, 0.080, 0.090),
  (3, "wagon", "red", "box", 0.300, -0.080, 0.090),
  (4, "wagon", "red", "box", 0.300, -0.240, 0.090),
  (5, "locomotive", "black", "box", 0.450, 0.230, 0.180),
  (6, "locomotive", "black", "box", 0.450, 0.060, 0.110),
  (7, "locomotive", "green", "box", 0.450, -0.090, 0.110),
  (8, "signal", "red", "cylinder", 0.450, -0.230, 0.100),
  (9, "figurine", "yellow", "cylinder", 0.600, 0.200, 0.050),
  (10, "figurine", "blue", "cylinder", 0.600, 0.080, 0.050),
  (11, "figurine", "yellow", "cylinder", 0.600, -0.040, 0.050),
  (12, "tree", "green", "cone", 0.600, -0.200, 0.140),
  (13, "box", "red", "box", 0.770, 0.430, 0.240),
  (14, "box", "red", "box", 0.770, -0.430, 0.240),
  (15, "tray", "green", "box", 0.330, -0.540, 0.280),
  (16, "wagon", "red", "box", 0.310, -0.510, 0.090),
  (17, "figurine", "blue", "cylinder", 0.360, -0.570, 0.050),
  (18, "bin", "grey", "cylinder", 0.330, 0.540, 0.240),
]),
"seed_bench": ("blind set 33: gardening seed-tray table (en). Front row 5 plant tags white/yellow/white/white/"
  "yellow; row 2 peat pellets big brown 6 / small brown 7 / small black 8, green sapling 9; row 3 misters green "
  "10 / white 11, white cloche 12. TWO BLACK TRAYS on the left, front (13) and back (14); white basket front "
  "right (15, empty); green bucket back right (16) holding a small brown pellet 17 and a white tag 18.", [
  (1, "tag", "white", "box", 0.290, 0.250, 0.080),
  (2, "tag", "yellow", "box", 0.290, 0.125, 0.080),
  (3, "tag", "white", "box", 0.290, 0.000, 0.080),
  (4, "tag", "white", "box", 0.290, -0.125, 0.080),
  (5, "tag", "yellow", "box", 0.290, -0.250, 0.080),
  (6, "pellet", "brown", "cylinder", 0.440, 0.230, 0.070),
  (7, "pellet", "brown", "cylinder", 0.440, 0.100, 0.045),
  (8, "pellet", "black", "cylinder", 0.440, -0.030, 0.045),
  (9, "sapling", "green", "cone", 0.440, -0.190, 0.150),
  (10, "mister", "green", "cylinder", 0.590, 0.200, 0.150),
  (11, "mister", "white", "cylinder", 0.590, 0.060, 0.150),
  (12, "cloche", "white", "sphere", 0.590, -0.110, 0.180),
  (13, "tray", "black", "box", 0.325, 0.505, 0.260),
  (14, "tray", "black", "box", 0.760, 0.500, 0.260),
  (15, "basket", "white", "box", 0.330, -0.530, 0.240),
  (16, "bucket", "green", "cylinder", 0.770, -0.450, 0.240),
  (17, "pellet", "brown", "cylinder", 0.750, -0.430, 0.045),
  (18, "tag", "white", "box", 0.790, -0.470, 0.080),
]),
"zh_wucan": ("blind set 33: 儿童午餐盒打包台 (zh values). Front row 5 果冻 红/橙/红/红/绿; row 2 酸奶 大白 6 / "
  "小白 7 / 小粉 8, 红香肠 9; row 3 奶酪 黄 10 / 黄 11, 橙子 12 (fruit), 绿海苔 13. 粉碗 front left (14) holding "
  "a 红果冻 18 and a 黄奶酪 19; TWO BLUE 盒子 on the right, front (15) and back (16); 白篮子 back left (17, empty).", [
  (1, "果冻", "红色", "圆柱体", 0.300, 0.240, 0.050),
  (2, "果冻", "橙色", "圆柱体", 0.300, 0.120, 0.050),
  (3, "果冻", "红色", "圆柱体", 0.300, 0.000, 0.050),
  (4, "果冻", "红色", "圆柱体", 0.300, -0.120, 0.050),
  (5, "果冻", "绿色", "圆柱体", 0.300, -0.240, 0.050),
  (6, "酸奶", "白色", "圆柱体", 0.450, 0.220, 0.110),
  (7, "酸奶", "白色", "圆柱体", 0.450, 0.080, 0.070),
  (8, "酸奶", "粉色", "圆柱体", 0.450, -0.060, 0.070),
  (9, "香肠", "红色", "圆柱体", 0.450, -0.200, 0.120),
  (10, "奶酪", "黄色", "长方体", 0.600, 0.190, 0.070),
  (11, "奶酪", "黄色", "长方体", 0.600, 0.060, 0.070),
  (12, "橙子", "橙色", "球体", 0.600, -0.080, 0.080),
  (13, "海苔", "绿色", "长方体", 0.600, -0.220, 0.090),
  (14, "碗", "粉色", "圆柱体", 0.315, 0.525, 0.200),
  (15, "盒子", "蓝色", "长方体", 0.330, -0.540, 0.240),
  (16, "盒子", "蓝色", "长方体", 0.760, -0.460, 0.240),
  (17, "篮子", "白色", "长方体", 0.770, 0.420, 0.260),
  (18, "果冻", "红色", "圆柱体", 0.305, 0.515, 0.050),
  (19, "奶酪", "黄色", "长方体", 0.335, 0.545, 0.070),
]),
"zh_yaodian": ("blind set 33: 药店柜台 (zh values). Front row 4 胶囊 红/白/红/红 (even: no middle 胶囊; middle red = 3); "
  "row 2 喷雾 大绿 5 / 小绿 6 / 小白 7, 蓝退热贴 8; row 3 绷带 白 9 / 白 10 / 白 11, 棕碘伏 12; back row 维生素 黄 13 / "
  "橙 14. 绿托盘 front left (15) holding a 红胶囊 19 and a 白绷带 20; 黄桶 front right (16, empty); TWO WHITE 篮子 at "
  "the back, left (17) and right (18).", [
  (1, "胶囊", "红色", "圆柱体", 0.290, 0.210, 0.040),
  (2, "胶囊", "白色", "圆柱体", 0.290, 0.070, 0.040),
  (3, "胶囊", "红色", "圆柱体", 0.290, -0.070, 0.040),
  (4, "胶囊", "红色", "圆柱体", 0.290, -0.210, 0.040),
  (5, "喷雾", "绿色", "圆柱体", 0.440, 0.230, 0.160),
  (6, "喷雾", "绿色", "圆柱体", 0.440, 0.080, 0.100),
  (7, "喷雾", "白色", "圆柱体", 0.440, -0.070, 0.100),
  (8, "退热贴", "蓝色", "长方体", 0.440, -0.220, 0.090),
  (9, "绷带", "白色", "圆柱体", 0.590, 0.200, 0.080),
  (10, "绷带", "白色", "圆柱体", 0.590, 0.070, 0.080),
  (11, "绷带", "白色", "圆柱体", 0.590, -0.060, 0.080),
  (12, "碘伏", "棕色", "圆柱体", 0.590, -0.210, 0.110),
  (13, "维生素", "黄色", "圆柱体", 0.720, 0.050, 0.080),
  (14, "维生素", "橙色", "圆柱体", 0.720, -0.090, 0.080),
  (15, "托盘", "绿色", "长方体", 0.330, 0.530, 0.260),
  (16, "桶", "黄色", "圆柱体", 0.330, -0.530, 0.220),
  (17, "篮子", "白色", "长方体", 0.770, 0.430, 0.260),
  (18, "篮子", "白色", "长方体", 0.770, -0.430, 0.260),
  (19, "胶囊", "红色", "圆柱体", 0.310, 0.510, 0.040),
  (20, "绷带", "白色", "圆柱体", 0.360, 0.560, 0.080),
]),
}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', "<!-- %s -->" % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, s, x, y, size) in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + size / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, s, x, y, z, size))
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    print("wrote", ", ".join(sorted(SCENES)))


if __name__ == "__main__":
    main()
