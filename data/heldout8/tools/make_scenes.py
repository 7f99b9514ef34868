"""Writes the five semantic maps of blind set 8 (contracts §1).
Loose objects at z = 0.625 + size/2, containers at z = 0.650."""
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
CONT = {'box', 'basket', 'bin', 'tray', 'bowl', 'bucket', '盒子', '篮子', '托盘', '碗', '桶', '垃圾桶'}

SCENES = {
 'stationery': [
  (1, 'pen', 'red', 'cylinder', .300, .240, .140),
  (2, 'pen', 'blue', 'cylinder', .300, .120, .140),
  (3, 'pen', 'black', 'cylinder', .300, .000, .140),
  (4, 'pen', 'blue', 'cylinder', .300, -.120, .140),
  (5, 'pen', 'green', 'cylinder', .300, -.240, .140),
  (6, 'eraser', 'pink', 'box', .450, .200, .060),
  (7, 'eraser', 'pink', 'box', .450, .050, .040),
  (8, 'eraser', 'white', 'box', .450, -.100, .040),
  (9, 'stapler', 'black', 'box', .450, -.250, .150),
  (10, 'pencil', 'yellow', 'cylinder', .600, .150, .170),
  (11, 'pencil', 'red', 'cylinder', .600, -.050, .170),
  (12, 'eraser', 'green', 'box', .780, .010, .040),
  (13, 'box', 'blue', 'box', .780, .400, .220),
  (14, 'box', 'black', 'box', .780, .000, .220),
  (15, 'box', 'red', 'box', .780, -.400, .220),
 ],
 'cutlery': [
  (1, 'spoon', 'silver', 'cylinder', .300, .320, .180),
  (2, 'spoon', 'silver', 'cylinder', .440, .320, .120),
  (3, 'spoon', 'brown', 'cylinder', .580, .320, .180),
  (4, 'fork', 'silver', 'cylinder', .280, .120, .150),
  (5, 'fork', 'silver', 'cylinder', .280, .000, .150),
  (6, 'fork', 'silver', 'cylinder', .280, -.120, .150),
  (7, 'plate', 'white', 'cylinder', .360, -.340, .220),
  (8, 'plate', 'blue', 'cylinder', .620, -.320, .160),
  (9, 'lid', 'red', 'cylinder', .800, -.120, .100),
  (10, 'lid', 'green', 'cylinder', .800, .140, .100),
  (11, 'knife', 'silver', 'cylinder', .740, .330, .200),
  (12, 'fork', 'silver', 'cylinder', .560, .020, .150),
  (13, 'tray', 'grey', 'box', .550, .000, .260),
  (14, 'bucket', 'white', 'cylinder', .380, .620, .260),
  (15, 'box', 'brown', 'box', .380, -.640, .280),
 ],
 'veg_market': [
  (1, 'potato', 'brown', 'sphere', .280, .280, .110),
  (2, 'potato', 'brown', 'sphere', .280, .140, .070),
  (3, 'potato', 'brown', 'sphere', .280, .000, .070),
  (4, 'garlic', 'white', 'sphere', .280, -.140, .050),
  (5, 'garlic', 'white', 'sphere', .280, -.280, .050),
  (6, 'cucumber', 'green', 'cylinder', .420, .300, .200),
  (7, 'cucumber', 'green', 'cylinder', .420, .120, .200),
  (8, 'apricot', 'orange', 'sphere', .420, -.050, .050),
  (9, 'apricot', 'orange', 'sphere', .420, -.150, .050),
  (10, 'apricot', 'orange', 'sphere', .420, -.250, .050),
  (11, 'mango', 'yellow', 'ellipsoid', .560, .280, .110),
  (12, 'mango', 'green', 'ellipsoid', .560, .140, .110),
  (13, 'pear', 'yellow', 'sphere', .560, .000, .090),
  (14, 'pear', 'green', 'sphere', .560, -.140, .090),
  (15, 'orange', 'orange', 'sphere', .560, -.280, .080),
  (16, 'grapefruit', 'pink', 'sphere', .700, .200, .130),
  (17, 'grapefruit', 'yellow', 'sphere', .700, .000, .130),
  (18, 'coconut', 'brown', 'sphere', .700, -.200, .140),
  (19, 'basket', 'brown', 'box', .350, .620, .280),
  (20, 'bin', 'green', 'cylinder', .350, -.620, .280),
  (21, 'bucket', 'orange', 'cylinder', .860, .000, .240),
 ],
 'zh_wenju': [
  (1, '铅笔', '红色', '圆柱', .300, .200, .170),
  (2, '铅笔', '蓝色', '圆柱', .300, .050, .170),
  (3, '铅笔', '红色', '圆柱', .300, -.100, .170),
  (4, '尺子', '白色', '长方体', .300, -.260, .180),
  (5, '橡皮', '白色', '长方体', .450, .220, .060),
  (6, '橡皮', '白色', '长方体', .450, .080, .040),
  (7, '橡皮', '粉色', '长方体', .450, -.060, .040),
  (8, '剪刀', '红色', '长方体', .450, -.220, .140),
  (9, '订书机', '黑色', '长方体', .620, .150, .150),
  (10, '笔记本', '绿色', '长方体', .620, -.100, .200),
  (11, '铅笔', '黄色', '圆柱', .380, .570, .170),
  (12, '盒子', '黄色', '箱形', .360, .580, .260),
  (13, '篮子', '蓝色', '箱形', .360, -.580, .260),
  (14, '托盘', '黑色', '箱形', .820, .000, .240),
 ],
 'zh_guopu': [
  (1, '梨', '黄色', '球形', .300, .230, .090),
  (2, '梨', '绿色', '球形', .300, .090, .090),
  (3, '梨', '黄色', '球形', .300, -.010, .090),
  (4, '大蒜', '白色', '球形', .300, -.220, .050),
  (5, '芒果', '黄色', '椭球', .450, .240, .120),
  (6, '芒果', '黄色', '椭球', .450, .100, .085),
  (7, '芒果', '绿色', '椭球', .450, -.040, .085),
  (8, '杏', '橙色', '球形', .450, -.160, .050),
  (9, '杏', '橙色', '球形', .450, -.280, .050),
  (10, '柚子', '黄色', '球形', .620, .200, .140),
  (11, '椰子', '棕色', '球形', .620, .000, .150),
  (12, '土豆', '棕色', '球形', .620, -.180, .110),
  (13, '土豆', '棕色', '球形', .620, -.320, .070),
  (14, '橙子', '橙色', '球形', .760, -.100, .080),
  (15, '黄瓜', '绿色', '圆柱', .400, -.580, .200),
  (16, '桶', '蓝色', '圆柱', .380, .600, .260),
  (17, '篮子', '棕色', '箱形', .380, -.600, .260),
  (18, '碗', '白色', '圆柱', .800, .250, .220),
  (19, '杏', '橙色', '球形', .800, .260, .050),
 ],
}

def write():
    os.makedirs(OUT, exist_ok=True)
    for name, objs in SCENES.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', '<semantic_map frame="robot">']
        for (i, n, c, sh, x, y, s) in objs:
            z = 0.650 if n in CONT else 0.625 + s / 2
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
        lines.append('</semantic_map>')
        with open(os.path.join(OUT, name + '.xml'), 'w', encoding='utf-8') as f:
            f.write('\n'.join(lines) + '\n')

if __name__ == '__main__':
    write()
