"""Throwaway: writes the five blind-14 maps (contracts §1). Objects at z = 0.625 + size/2,
containers at z = 0.650."""
import os
TOP = 0.625
CONT = {"box", "basket", "bowl", "bucket", "tray", "bin", "盒子", "篮子", "碗", "桶", "托盘"}
S = {}
S["first_aid"] = ("blind set 14: First-aid shelf: front row of 5 vials (blue, white, blue, blue, green; one size); row 2 white gauze rolls big/small, blue mask, white mask; row 3 inhalers red/blue, sprays big green / small white. White box (left), red box (right), white tray (back) holding a blue vial (17) and a small white gauze roll (18).", [
 (1, "vial", "blue", "cylinder", .300, .240, .060),
 (2, "vial", "white", "cylinder", .300, .120, .060),
 (3, "vial", "blue", "cylinder", .300, .000, .060),
 (4, "vial", "blue", "cylinder", .300, -.120, .060),
 (5, "vial", "green", "cylinder", .300, -.240, .060),
 (6, "gauze", "white", "cylinder", .450, .250, .110),
 (7, "gauze", "white", "cylinder", .450, .120, .070),
 (8, "mask", "blue", "box", .450, -.020, .150),
 (9, "mask", "white", "box", .450, -.180, .150),
 (10, "inhaler", "red", "box", .600, .220, .090),
 (11, "inhaler", "blue", "box", .600, .080, .090),
 (12, "spray", "green", "cylinder", .600, -.060, .140),
 (13, "spray", "white", "cylinder", .600, -.200, .090),
 (14, "box", "white", "box", .320, .560, .240),
 (15, "box", "red", "box", .320, -.560, .240),
 (16, "tray", "white", "box", .800, .000, .300),
 (17, "vial", "blue", "cylinder", .790, .040, .060),
 (18, "gauze", "white", "cylinder", .810, -.060, .070),
])
S["writing_desk"] = ("blind set 14: Writing desk, crowded (16 loose): front row of 5 highlighters (yellow, green, yellow, pink, yellow; one size); row 2 sharpeners big blue / small blue / small red, envelopes big/small white; row 3 stamps red/black, silver ruler, paper clips silver/black, yellow notepad. Blue tray (left), black bin (right), blue box (back) holding a pink highlighter (20) and a silver clip (21).", [
 (1, "highlighter", "yellow", "cylinder", .280, .260, .120),
 (2, "highlighter", "green", "cylinder", .280, .140, .120),
 (3, "highlighter", "yellow", "cylinder", .280, .020, .120),
 (4, "highlighter", "pink", "cylinder", .280, -.100, .120),
 (5, "highlighter", "yellow", "cylinder", .280, -.220, .120),
 (6, "sharpener", "blue", "box", .430, .290, .070),
 (7, "sharpener", "blue", "box", .430, .180, .045),
 (8, "sharpener", "red", "box", .430, .070, .045),
 (9, "envelope", "white", "box", .430, -.070, .180),
 (10, "envelope", "white", "box", .430, -.230, .120),
 (11, "stamp", "red", "cylinder", .590, .260, .040),
 (12, "stamp", "black", "cylinder", .590, .150, .040),
 (13, "ruler", "silver", "box", .590, .020, .200),
 (14, "clip", "silver", "box", .590, -.100, .030),
 (15, "clip", "black", "box", .590, -.180, .030),
 (16, "notepad", "yellow", "box", .590, -.290, .100),
 (17, "tray", "blue", "box", .330, .580, .260),
 (18, "bin", "black", "cylinder", .330, -.580, .240),
 (19, "box", "blue", "box", .820, .100, .240),
 (20, "highlighter", "pink", "cylinder", .810, .130, .120),
 (21, "clip", "silver", "box", .830, .060, .030),
])
S["craft_corner"] = ("blind set 14: Children's craft table: front row of 4 feathers (red, yellow, red, purple; one size); row 2 pompoms big pink / small pink / small orange, glitter tubes gold/silver; row 3 clay pots red/blue, stickers orange/yellow. TWO YELLOW baskets, one front left (14) and one back right (15); purple bowl (back left) holding a small orange pompom (17) and a red feather (18).", [
 (1, "feather", "red", "box", .300, .210, .150),
 (2, "feather", "yellow", "box", .300, .070, .150),
 (3, "feather", "red", "box", .300, -.070, .150),
 (4, "feather", "purple", "box", .300, -.210, .150),
 (5, "pompom", "pink", "sphere", .450, .240, .060),
 (6, "pompom", "pink", "sphere", .450, .130, .035),
 (7, "pompom", "orange", "sphere", .450, .020, .035),
 (8, "glitter", "gold", "cylinder", .450, -.120, .100),
 (9, "glitter", "silver", "cylinder", .450, -.250, .100),
 (10, "clay", "red", "cylinder", .600, .200, .080),
 (11, "clay", "blue", "cylinder", .600, .060, .080),
 (12, "sticker", "orange", "box", .600, -.080, .060),
 (13, "sticker", "yellow", "box", .600, -.220, .060),
 (14, "basket", "yellow", "box", .300, .550, .280),
 (15, "basket", "yellow", "box", .720, -.520, .280),
 (16, "bowl", "purple", "cylinder", .800, .200, .200),
 (17, "pompom", "orange", "sphere", .800, .220, .035),
 (18, "feather", "red", "box", .810, .170, .150),
])
S["zh_yaofang"] = ("blind set 14: 药房货架: 前排眼药水 白/蓝/白/白 (一样大); 第二排纱布卷 白大/白小, 创可贴 粉/黄/粉; 第三排止咳糖浆 棕大/棕小, 白酒精棉, 红药膏. 蓝篮子(左), 蓝盒子(右), 白托盘(后, 里面有蓝眼药水 17 和粉创可贴 18).", [
 (1, "眼药水", "白色", "圆柱", .290, .230, .070),
 (2, "眼药水", "蓝色", "圆柱", .290, .110, .070),
 (3, "眼药水", "白色", "圆柱", .290, -.010, .070),
 (4, "眼药水", "白色", "圆柱", .290, -.130, .070),
 (5, "纱布卷", "白色", "圆柱", .440, .260, .110),
 (6, "纱布卷", "白色", "圆柱", .440, .140, .070),
 (7, "创可贴", "粉色", "方形", .440, .020, .080),
 (8, "创可贴", "黄色", "方形", .440, -.100, .080),
 (9, "创可贴", "粉色", "方形", .440, -.220, .080),
 (10, "止咳糖浆", "棕色", "圆柱", .600, .230, .160),
 (11, "止咳糖浆", "棕色", "圆柱", .600, .080, .110),
 (12, "酒精棉", "白色", "方形", .600, -.060, .060),
 (13, "药膏", "红色", "方形", .600, -.200, .100),
 (14, "篮子", "蓝色", "方形", .330, .560, .280),
 (15, "盒子", "蓝色", "方形", .340, -.570, .240),
 (16, "托盘", "白色", "方形", .800, -.050, .300),
 (17, "眼药水", "蓝色", "圆柱", .790, -.020, .070),
 (18, "创可贴", "粉色", "方形", .820, -.100, .080),
])
S["zh_meishu"] = ("blind set 14: 儿童美术桌: 前排水彩笔 红/黄/红/蓝 (一样大); 第二排橡皮泥 红大/红小/绿小, 胶水瓶 白/黄; 第三排粉贴纸本, 亮片瓶 金/银, 紫扭扭棒. 黄篮子(左), 红碗(右), 黄盒子(后, 里面有红水彩笔 17 和绿色小橡皮泥 18).", [
 (1, "水彩笔", "红色", "圆柱", .300, .240, .130),
 (2, "水彩笔", "黄色", "圆柱", .300, .110, .130),
 (3, "水彩笔", "红色", "圆柱", .300, -.020, .130),
 (4, "水彩笔", "蓝色", "圆柱", .300, -.150, .130),
 (5, "橡皮泥", "红色", "圆柱", .450, .260, .090),
 (6, "橡皮泥", "红色", "圆柱", .450, .140, .060),
 (7, "橡皮泥", "绿色", "圆柱", .450, .020, .060),
 (8, "胶水瓶", "白色", "圆柱", .450, -.110, .100),
 (9, "胶水瓶", "黄色", "圆柱", .450, -.240, .100),
 (10, "贴纸本", "粉色", "方形", .600, .220, .150),
 (11, "亮片瓶", "金色", "圆柱", .600, .070, .080),
 (12, "亮片瓶", "银色", "圆柱", .600, -.070, .080),
 (13, "扭扭棒", "紫色", "圆柱", .600, -.220, .140),
 (14, "篮子", "黄色", "方形", .320, .560, .280),
 (15, "碗", "红色", "圆柱", .320, -.540, .220),
 (16, "盒子", "黄色", "方形", .800, .050, .260),
 (17, "水彩笔", "红色", "圆柱", .790, .080, .130),
 (18, "橡皮泥", "绿色", "圆柱", .810, .000, .060),
])
if __name__ == "__main__":
    d = os.path.join(os.path.dirname(__file__), "..", "scenes")
    for name, (comment, objs) in S.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- {comment} -->", '<semantic_map frame="robot">']
        for i, n, c, sh, x, y, s in objs:
            z = 0.650 if n in CONT else TOP + s / 2
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
        lines.append("</semantic_map>")
        open(os.path.join(d, name + ".xml"), "w", encoding="utf-8").write("\n".join(lines) + "\n")
