"""Writes the five maps of blind set 36 (objects at z = 0.625 + size/2, containers at 0.650)."""
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "scenes")
CONTAINERS = {"basket", "box", "bin", "tray", "bowl", "bucket",
              "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}

# (id, name, color, shape, x, y, size)
SCENES = {
 "minibar_trolley": (
  "blind set 36: hotel minibar restock trolley. Front row 5 sodas red/red/silver/red/green; "
  "row 2 beers big brown 6 / small brown 7 / small green 8, chocolates brown 9 / white 10; "
  "row 3 wines red 11 / white 12, yellow crackers 13, 14. Red box front left (15) holding a green "
  "soda 19 and a brown chocolate 20; TWO BLACK BASKETS on the right, front (16) and back (17, "
  "holding a small brown beer 21); white bin back left (18).",
  [(1, "soda", "red", "cylinder", .300, .260, .070),
   (2, "soda", "red", "cylinder", .300, .120, .070),
   (3, "soda", "silver", "cylinder", .300, -.020, .070),
   (4, "soda", "red", "cylinder", .300, -.160, .070),
   (5, "soda", "green", "cylinder", .300, -.300, .070),
   (6, "beer", "brown", "bottle", .450, .250, .180),
   (7, "beer", "brown", "bottle", .450, .100, .120),
   (8, "beer", "green", "bottle", .450, -.050, .120),
   (9, "chocolate", "brown", "box", .450, -.200, .100),
   (10, "chocolate", "white", "box", .450, -.340, .100),
   (11, "wine", "red", "bottle", .600, .220, .160),
   (12, "wine", "white", "bottle", .600, .060, .160),
   (13, "cracker", "yellow", "box", .600, -.100, .080),
   (14, "cracker", "yellow", "box", .600, -.250, .080),
   (15, "box", "red", "box", .330, .520, .260),
   (16, "basket", "black", "box", .320, -.520, .280),
   (17, "basket", "black", "box", .760, -.500, .280),
   (18, "bin", "white", "cylinder", .770, .460, .260),
   (19, "soda", "green", "cylinder", .300, .490, .070),
   (20, "chocolate", "brown", "box", .370, .560, .100),
   (21, "beer", "brown", "bottle", .740, -.470, .120)]),
 "sample_bench": (
  "blind set 36: laboratory sample bench. Front row 4 stoppers black/red/black/black (even row, "
  "middle black = 3); row 2 crucibles big white 5 / small white 6 / small grey 7, white pestle 8; "
  "row 3 cassettes blue 9 / pink 10 / blue 11, silver stirrer 12. TWO WHITE BOXES front left (13) "
  "and front right (14); silver tray at the back (15) holding a pink cassette 17 and a black "
  "stopper 18; yellow bin back left (16).",
  [(1, "stopper", "black", "cylinder", .300, .250, .040),
   (2, "stopper", "red", "cylinder", .300, .110, .040),
   (3, "stopper", "black", "cylinder", .300, -.030, .040),
   (4, "stopper", "black", "cylinder", .300, -.170, .040),
   (5, "crucible", "white", "cylinder", .450, .230, .090),
   (6, "crucible", "white", "cylinder", .450, .090, .060),
   (7, "crucible", "grey", "cylinder", .450, -.060, .060),
   (8, "pestle", "white", "cylinder", .450, -.220, .120),
   (9, "cassette", "blue", "box", .600, .200, .040),
   (10, "cassette", "pink", "box", .600, .060, .040),
   (11, "cassette", "blue", "box", .600, -.080, .040),
   (12, "stirrer", "silver", "cylinder", .600, -.230, .150),
   (13, "box", "white", "box", .360, .535, .260),
   (14, "box", "white", "box", .360, -.535, .260),
   (15, "tray", "silver", "box", .800, -.050, .300),
   (16, "bin", "yellow", "cylinder", .780, .450, .260),
   (17, "cassette", "pink", "box", .780, -.020, .040),
   (18, "stopper", "black", "cylinder", .830, -.090, .040)]),
 "cheese_stall": (
  "blind set 36: farmers' market cheese and bread stall. Front row goudas red 1 / yellow 2 / red 3, "
  "white brie 4; row 2 cheddars big orange 5 / small orange 6 / small white 7, white brie 8; row 3 "
  "brown sourdoughs 9 and 11 either side of a yellow focaccia 10. White tray front left (12) holding "
  "a small white cheddar 16 and a red gouda 17; green box front right (13); TWO YELLOW BASKETS at "
  "the back, left (14) and right (15).",
  [(1, "gouda", "red", "cylinder", .300, .220, .120),
   (2, "gouda", "yellow", "cylinder", .300, .070, .120),
   (3, "gouda", "red", "cylinder", .300, -.080, .120),
   (4, "brie", "white", "cylinder", .300, -.230, .110),
   (5, "cheddar", "orange", "box", .450, .240, .140),
   (6, "cheddar", "orange", "box", .450, .090, .090),
   (7, "cheddar", "white", "box", .450, -.060, .090),
   (8, "brie", "white", "cylinder", .450, -.220, .110),
   (9, "sourdough", "brown", "sphere", .620, .200, .200),
   (10, "focaccia", "yellow", "box", .620, .010, .180),
   (11, "sourdough", "brown", "sphere", .620, -.190, .200),
   (12, "tray", "white", "box", .320, .500, .280),
   (13, "box", "green", "box", .330, -.520, .260),
   (14, "basket", "yellow", "box", .800, .360, .280),
   (15, "basket", "yellow", "box", .800, -.360, .280),
   (16, "cheddar", "white", "box", .300, .480, .090),
   (17, "gouda", "red", "cylinder", .350, .530, .120)]),
 "zh_anjiantai": (
  "blind set 36: 机场安检托盘台 (Chinese values). Front row 5 护照 红/蓝/绿/红/红; row 2 钱包 大黑 6 / "
  "小黑 7 / 小棕 8, 银手表 9; row 3 充电宝 白 10 / 黑 11, 红打火机 12, 黑墨镜 13. 蓝盒子 front left "
  "(14) holding a 红护照 18 and a 银手表 19; 红垃圾桶 front right (15); TWO GREY 托盘 at the back, left "
  "(16, holding a 黑皮带 20) and right (17).",
  [(1, "护照", "红色", "长方体", .300, .240, .130),
   (2, "护照", "蓝色", "长方体", .300, .100, .130),
   (3, "护照", "绿色", "长方体", .300, -.040, .130),
   (4, "护照", "红色", "长方体", .300, -.180, .130),
   (5, "护照", "红色", "长方体", .300, -.320, .130),
   (6, "钱包", "黑色", "长方体", .460, .240, .200),
   (7, "钱包", "黑色", "长方体", .460, .080, .120),
   (8, "钱包", "棕色", "长方体", .460, -.080, .120),
   (9, "手表", "银色", "圆柱体", .460, -.240, .080),
   (10, "充电宝", "白色", "长方体", .620, .200, .140),
   (11, "充电宝", "黑色", "长方体", .620, .040, .140),
   (12, "打火机", "红色", "长方体", .620, -.120, .070),
   (13, "墨镜", "黑色", "长方体", .620, -.290, .150),
   (14, "盒子", "蓝色", "长方体", .320, .530, .260),
   (15, "垃圾桶", "红色", "圆柱体", .330, -.560, .240),
   (16, "托盘", "灰色", "长方体", .820, .300, .300),
   (17, "托盘", "灰色", "长方体", .820, -.300, .300),
   (18, "护照", "红色", "长方体", .300, .510, .130),
   (19, "手表", "银色", "圆柱体", .350, .560, .080),
   (20, "皮带", "黑色", "圆柱体", .820, .330, .120)]),
 "zh_mianbaotan": (
  "blind set 36: 面包芝士摊 (Chinese values). Front row 4 餐包 白/棕/白/白 (even row, middle 白 = 3); "
  "row 2 芝士 大黄 5 / 小黄 6 / 小白 7, 棕贝果 8; row 3 黄牛角包 9, 10, 棕法棍 11, 红果酱 12. TWO BROWN "
  "篮子 on the left, front (13, holding a 棕餐包 19) and back (14); 白托盘 front right (15) holding a "
  "棕贝果 17 and a 小白芝士 18; 红盒子 back right (16).",
  [(1, "餐包", "白色", "球体", .300, .240, .080),
   (2, "餐包", "棕色", "球体", .300, .100, .080),
   (3, "餐包", "白色", "球体", .300, -.040, .080),
   (4, "餐包", "白色", "球体", .300, -.180, .080),
   (5, "芝士", "黄色", "长方体", .450, .240, .130),
   (6, "芝士", "黄色", "长方体", .450, .100, .080),
   (7, "芝士", "白色", "长方体", .450, -.040, .080),
   (8, "贝果", "棕色", "圆环", .450, -.200, .100),
   (9, "牛角包", "黄色", "长方体", .600, .200, .120),
   (10, "牛角包", "黄色", "长方体", .600, .050, .120),
   (11, "法棍", "棕色", "圆柱体", .600, -.130, .280),
   (12, "果酱", "红色", "圆柱体", .600, -.320, .080),
   (13, "篮子", "棕色", "长方体", .330, .520, .280),
   (14, "篮子", "棕色", "长方体", .780, .480, .280),
   (15, "托盘", "白色", "长方体", .330, -.530, .280),
   (16, "盒子", "红色", "长方体", .790, -.450, .260),
   (17, "贝果", "棕色", "圆环", .310, -.510, .100),
   (18, "芝士", "白色", "长方体", .360, -.560, .080),
   (19, "餐包", "棕色", "球体", .340, .500, .080)]),
}


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->",
                 '<semantic_map frame="robot">']
        for i, n, c, s, x, y, size in objs:
            z = 0.650 if n in CONTAINERS else 0.625 + size / 2
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" x="{x:.3f}" '
                         f'y="{y:.3f}" z="{z:.4f}" size="{size:.3f}"/>')
        lines.append("</semantic_map>")
        with open(os.path.join(OUT, name + ".xml"), "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write()
