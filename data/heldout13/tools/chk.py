# throwaway: re-derives spatial / size / row picks used in the tables (ties < 11 mm refused)
import sys, os, math
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene import scene, dist
def loose(sc, **f):
    return [o for o in scene(sc).values() if not o['cont'] and not o['in'] and all(o[k]==v for k,v in f.items())]
def pick(objs, key, rev=False):
    s = sorted(objs, key=key, reverse=rev)
    if len(s) > 1: assert abs(key(s[0]) - key(s[1])) >= 0.011, ('tie', [o['id'] for o in s[:2]])
    return s[0]['id']
L = lambda o: o['y']; N = lambda o: dist(o); X = lambda o: o['x']; Z = lambda o: o['size']
def mid(objs):
    assert len(objs) % 2 == 1, 'even'; return sorted(objs, key=L)[len(objs)//2]['id']
def row(sc, x): return [o for o in loose(sc) if abs(o['x']-x) < 0.005]
C = [
 ('G silver middle', mid(loose('garden_shed',name='padlock',color='silver')), 4),
 ('G padlock nearest', pick(loose('garden_shed',name='padlock'),N), 3),
 ('G hook nearest', pick(loose('garden_shed',name='hook'),N), 9),
 ('G hook right', pick(loose('garden_shed',name='hook'),L), 10),
 ('G red leftmost', pick(loose('garden_shed',name='padlock',color='red'),L,True), 1),
 ('G back row middle', mid(row('garden_shed',0.58)), 13),
 ('G silver far right', pick(loose('garden_shed',name='padlock',color='silver'),L), 5),
 ('H leftmost clamp', pick(loose('hardware_counter',name='clamp'),L,True), 1),
 ('H rightmost clamp', pick(loose('hardware_counter',name='clamp'),L), 4),
 ('H 2nd from right clamp', sorted(loose('hardware_counter',name='clamp'),key=L)[1]['id'], 3),
 ('H back row middle', mid(row('hardware_counter',0.60)), 10),
 ('H silver hinge left', pick(loose('hardware_counter',name='hinge',color='silver'),L,True), 9),
 ('H big bolt', pick(loose('hardware_counter',name='bolt'),Z,True), 5),
 ('B pink middle', mid(loose('bakery',name='cupcake',color='pink')), 3),
 ('B pink far right', pick(loose('bakery',name='cupcake',color='pink'),L), 5),
 ('B muffin big', pick(loose('bakery',name='muffin'),Z,True), 6),
 ('B muffin far left', pick(loose('bakery',name='muffin'),L,True), 6),
 ('W silver middle', mid(loose('zh_wujin',name='螺丝',color='银色')), 2),
 ('W leftmost 螺丝', pick(loose('zh_wujin',name='螺丝'),L,True), 1),
 ('W row2 rightmost', pick(row('zh_wujin',0.44),L), 8),
 ('W row3 rightmost', pick(row('zh_wujin',0.58),L), 12),
 ('W 卷尺 left', pick(loose('zh_wujin',name='卷尺'),L,True), 9),
 ('W 螺丝刀 right', pick(loose('zh_wujin',name='螺丝刀'),L), 6),
 ('W 扳手 big', pick(loose('zh_wujin',name='扳手'),Z,True), 7),
 ('M 菠萝包 middle', mid(loose('zh_bengdian',name='菠萝包')), 2),
 ('M 菠萝包 right', pick(loose('zh_bengdian',name='菠萝包'),L), 3),
 ('M 叉烧包 nearest', pick(loose('zh_bengdian',name='叉烧包'),N), 4),
 ('M 叉烧包 front', pick(loose('zh_bengdian',name='叉烧包'),X), 4),
 ('M 老婆饼 right', pick(loose('zh_bengdian',name='老婆饼'),L), 7),
 ('M row2 rightmost', pick(row('zh_bengdian',0.45),L), 8),
 ('M 小菠萝包 right', pick([o for o in loose('zh_bengdian',name='菠萝包') if o['size']<0.1],L), 3),
]
bad = 0
for name, got, want in C:
    if got != want: print('BAD', name, got, want); bad += 1
print(len(C), 'checks,', bad, 'bad')
