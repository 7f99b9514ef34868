"""Writes the five blind-39 maps (contracts section 1).
Loose objects at z = 0.625 + size/2, containers at z = 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONT = {'basket', 'box', 'bin', 'tray', 'bowl', 'bucket',
        '篮子', '盒子', '垃圾桶', '托盘', '碗', '桶'}

# (id, name, colour, shape, x, y, size)
SCENES = {
 'spice_cupboard': ("home kitchen spice and tea shelf. Front row teacups white 1 / blue 2 / white 3 / white 4 + green cruet 5; row 2 caddies big black 6 / small black 7 / small green 8 + grey mortar 9; row 3 red paprika 10, yellow turmeric 11, brown cumin 12, silver infuser 13; white saucer 14 behind the turmeric. TWO BROWN BASKETS front left (15) and front right (16, holding a small green caddy 20); black tray back left (17, holding a white teacup 19); red box back right (18).", [
  (1, 'teacup', 'white', 'cylinder', .290, .250, .080),
  (2, 'teacup', 'blue', 'cylinder', .290, .110, .080),
  (3, 'teacup', 'white', 'cylinder', .290, -.030, .080),
  (4, 'teacup', 'white', 'cylinder', .290, -.170, .080),
  (5, 'cruet', 'green', 'cylinder', .290, -.320, .120),
  (6, 'caddy', 'black', 'cylinder', .450, .240, .150),
  (7, 'caddy', 'black', 'cylinder', .450, .075, .090),
  (8, 'caddy', 'green', 'cylinder', .450, -.075, .090),
  (9, 'mortar', 'grey', 'cylinder', .450, -.240, .130),
  (10, 'paprika', 'red', 'cylinder', .610, .215, .070),
  (11, 'turmeric', 'yellow', 'cylinder', .610, .075, .070),
  (12, 'cumin', 'brown', 'cylinder', .610, -.075, .070),
  (13, 'infuser', 'silver', 'sphere', .610, -.235, .060),
  (14, 'saucer', 'white', 'cylinder', .705, .075, .100),
  (15, 'basket', 'brown', 'box', .350, .505, .260),
  (16, 'basket', 'brown', 'box', .350, -.525, .260),
  (17, 'tray', 'black', 'box', .785, .320, .280),
  (18, 'box', 'red', 'box', .780, -.330, .240),
  (19, 'teacup', 'white', 'cylinder', .770, .300, .080),
  (20, 'caddy', 'green', 'cylinder', .360, -.500, .090),
 ]),
 'recycling_station': ("recycling sorting station, crowded (16 loose). Front row caps blue 1 / red 2 / white 3 / blue 4 / blue 5 (one size); row 2 jugs big white 6 / small white 7 / small green 8 + grey newspaper 9; row 3 brown corks 10, 11, silver foil 12, magazines yellow 13 / red 14; row 4 flyers white 15 / yellow 16. TWO YELLOW BINS front left (17, holding a blue cap 21) and front right (18); blue bin back left (19, holding a grey newspaper 23); green bin back right (20, holding a small green jug 22).", [
  (1, 'cap', 'blue', 'cylinder', .290, .260, .040),
  (2, 'cap', 'red', 'cylinder', .290, .130, .040),
  (3, 'cap', 'white', 'cylinder', .290, .000, .040),
  (4, 'cap', 'blue', 'cylinder', .290, -.130, .040),
  (5, 'cap', 'blue', 'cylinder', .290, -.260, .040),
  (6, 'jug', 'white', 'cylinder', .440, .235, .200),
  (7, 'jug', 'white', 'cylinder', .440, .065, .120),
  (8, 'jug', 'green', 'cylinder', .440, -.085, .120),
  (9, 'newspaper', 'grey', 'box', .440, -.255, .240),
  (10, 'cork', 'brown', 'cylinder', .600, .225, .040),
  (11, 'cork', 'brown', 'cylinder', .600, .115, .040),
  (12, 'foil', 'silver', 'sphere', .600, -.015, .090),
  (13, 'magazine', 'yellow', 'box', .600, -.165, .200),
  (14, 'magazine', 'red', 'box', .600, -.335, .200),
  (15, 'flyer', 'white', 'box', .735, .085, .150),
  (16, 'flyer', 'yellow', 'box', .735, -.085, .150),
  (17, 'bin', 'yellow', 'cylinder', .330, .525, .260),
  (18, 'bin', 'yellow', 'cylinder', .330, -.540, .260),
  (19, 'bin', 'blue', 'cylinder', .765, .405, .280),
  (20, 'bin', 'green', 'cylinder', .780, -.445, .260),
  (21, 'cap', 'blue', 'cylinder', .320, .545, .040),
  (22, 'jug', 'green', 'cylinder', .790, -.430, .120),
  (23, 'newspaper', 'grey', 'box', .775, .385, .240),
 ]),
 'angler_bench': ("fishing-tackle table. Front row rubber worms red 1 / green 2 / red 3 / red 4 (one size, even row); row 2 poppers big yellow 5 / small yellow 6 / small orange 7 + silver swivel 8; row 3 black headlamp 9, white bait tub 10, gold swivel 11, red headlamp 12; grey rag 13 behind the bait. TWO GREEN BOXES on the right at the same y, front (14) and back (15, holding a small yellow popper 19); grey bucket front left (16, holding a red worm 18); orange tray back left (17).", [
  (1, 'worm', 'red', 'cylinder', .300, .235, .060),
  (2, 'worm', 'green', 'cylinder', .300, .095, .060),
  (3, 'worm', 'red', 'cylinder', .300, -.045, .060),
  (4, 'worm', 'red', 'cylinder', .300, -.185, .060),
  (5, 'popper', 'yellow', 'cylinder', .455, .245, .110),
  (6, 'popper', 'yellow', 'cylinder', .455, .100, .070),
  (7, 'popper', 'orange', 'cylinder', .455, -.040, .070),
  (8, 'swivel', 'silver', 'box', .455, -.185, .030),
  (9, 'headlamp', 'black', 'box', .615, .205, .120),
  (10, 'bait', 'white', 'cylinder', .615, .045, .100),
  (11, 'swivel', 'gold', 'box', .615, -.110, .030),
  (12, 'headlamp', 'red', 'box', .615, -.265, .120),
  (13, 'rag', 'grey', 'box', .700, .045, .110),
  (14, 'box', 'green', 'box', .345, -.505, .240),
  (15, 'box', 'green', 'box', .765, -.505, .240),
  (16, 'bucket', 'grey', 'cylinder', .385, .505, .260),
  (17, 'tray', 'orange', 'box', .775, .395, .280),
  (18, 'worm', 'red', 'cylinder', .395, .520, .060),
  (19, 'popper', 'yellow', 'cylinder', .760, -.490, .070),
 ]),
 'zh_wenjudian': ("文具店柜台 (Chinese values). Front row 钢笔 黑1/蓝2/红3/黑4/黑5 (one size); row 2 计算器 大黑6/小黑7/小白8 + 银圆规9; row 3 荧光笔 黄10/绿11/黄12 + 白修正液13 + 红印泥14; 蓝墨水 15 behind the green 荧光笔. 红盒子 front left (16, holding a 黑钢笔 20); 绿篮子 front right (17); TWO GREY 托盘 at the back, left (18, holding a 白修正液 21) and right (19, holding a 黄荧光笔 22).", [
  (1, '钢笔', '黑色', '圆柱形', .290, .260, .140),
  (2, '钢笔', '蓝色', '圆柱形', .290, .130, .140),
  (3, '钢笔', '红色', '圆柱形', .290, .000, .140),
  (4, '钢笔', '黑色', '圆柱形', .290, -.130, .140),
  (5, '钢笔', '黑色', '圆柱形', .290, -.260, .140),
  (6, '计算器', '黑色', '长方体', .450, .240, .180),
  (7, '计算器', '黑色', '长方体', .450, .065, .110),
  (8, '计算器', '白色', '长方体', .450, -.085, .110),
  (9, '圆规', '银色', '长方体', .450, -.240, .140),
  (10, '荧光笔', '黄色', '圆柱形', .610, .225, .110),
  (11, '荧光笔', '绿色', '圆柱形', .610, .095, .110),
  (12, '荧光笔', '黄色', '圆柱形', .610, -.035, .110),
  (13, '修正液', '白色', '圆柱形', .610, -.165, .090),
  (14, '印泥', '红色', '圆柱形', .610, -.295, .080),
  (15, '墨水', '蓝色', '圆柱形', .700, .095, .080),
  (16, '盒子', '红色', '长方体', .345, .505, .240),
  (17, '篮子', '绿色', '长方体', .355, -.515, .260),
  (18, '托盘', '灰色', '长方体', .780, .345, .280),
  (19, '托盘', '灰色', '长方体', .785, -.355, .280),
  (20, '钢笔', '黑色', '圆柱形', .355, .495, .140),
  (21, '修正液', '白色', '圆柱形', .795, .365, .090),
  (22, '荧光笔', '黄色', '圆柱形', .770, -.340, .110),
 ]),
 'zh_huishouzhan': ("回收分类站 (Chinese values). Front row 易拉罐 红1/银2/红3/蓝4 (one size, even row); row 2 塑料瓶 大绿5/小绿6/小白7 + 蓝瓶盖8; row 3 电池 黄9/黄10/黑11 + 白灯泡12 + 灰报纸13; 棕玻璃瓶 14 behind the black 电池. TWO BLUE 垃圾桶 on the left at the same y, front (15, holding a 银易拉罐 19) and back (16, holding a 小绿塑料瓶 21); 黄盒子 front right (17, holding a 黑电池 20); 红垃圾桶 back right (18).", [
  (1, '易拉罐', '红色', '圆柱形', .300, .235, .100),
  (2, '易拉罐', '银色', '圆柱形', .300, .095, .100),
  (3, '易拉罐', '红色', '圆柱形', .300, -.045, .100),
  (4, '易拉罐', '蓝色', '圆柱形', .300, -.185, .100),
  (5, '塑料瓶', '绿色', '圆柱形', .460, .240, .220),
  (6, '塑料瓶', '绿色', '圆柱形', .460, .070, .140),
  (7, '塑料瓶', '白色', '圆柱形', .460, -.080, .140),
  (8, '瓶盖', '蓝色', '圆柱形', .460, -.225, .040),
  (9, '电池', '黄色', '圆柱形', .620, .225, .050),
  (10, '电池', '黄色', '圆柱形', .620, .105, .050),
  (11, '电池', '黑色', '圆柱形', .620, -.015, .050),
  (12, '灯泡', '白色', '球形', .620, -.140, .080),
  (13, '报纸', '灰色', '长方体', .620, -.290, .240),
  (14, '玻璃瓶', '棕色', '圆柱形', .700, -.015, .100),
  (15, '垃圾桶', '蓝色', '圆柱形', .335, .510, .260),
  (16, '垃圾桶', '蓝色', '圆柱形', .760, .510, .260),
  (17, '盒子', '黄色', '长方体', .328, -.497, .220),
  (18, '垃圾桶', '红色', '圆柱形', .775, -.420, .260),
  (19, '易拉罐', '银色', '圆柱形', .345, .520, .100),
  (20, '电池', '黑色', '圆柱形', .342, -.485, .050),
  (21, '塑料瓶', '绿色', '圆柱形', .750, .500, .140),
 ]),
}


def write():
    os.makedirs(OUT, exist_ok=True)
    for name, (comment, objs) in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>',
                 '<!-- blind set 39: %s -->' % comment,
                 '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, sz) in objs:
            z = 0.650 if n in CONT else 0.625 + sz / 2
            lines.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'
                         % (i, n, c, sh, x, y, z, sz))
        lines.append('</semantic_map>')
        open(os.path.join(OUT, name + '.xml'), 'w', encoding='utf-8').write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    write()
