# throwaway: writes the five maps (contracts §1)
import os
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, '..', 'scenes')
C = 'container'
S = {
 'garden_shed': [
  # front row x=0.30: padlocks
  (1,'padlock','red','box',0.300,0.240,0.060),
  (2,'padlock','silver','box',0.300,0.120,0.060),
  (3,'padlock','red','box',0.300,0.000,0.060),
  (4,'padlock','silver','box',0.300,-0.120,0.060),
  (5,'padlock','silver','box',0.300,-0.240,0.060),
  # row 2 x=0.44
  (6,'sprayer','green','cylinder',0.440,0.230,0.200),
  (7,'sprayer','green','cylinder',0.440,0.110,0.130),
  (8,'sprayer','white','cylinder',0.440,-0.010,0.130),
  (9,'hook','black','irregular',0.440,-0.130,0.080),
  (10,'hook','black','irregular',0.440,-0.250,0.080),
  # row 3 x=0.58
  (11,'funnel','orange','cone',0.580,0.220,0.110),
  (12,'funnel','green','cone',0.580,0.100,0.110),
  (13,'torch','yellow','cylinder',0.580,-0.020,0.150),
  (14,'gnome','red','irregular',0.580,-0.140,0.160),
  (15,'torch','black','cylinder',0.580,-0.260,0.150),
  # containers
  (16,'bucket','green','cylinder',0.400,0.470,0.260),
  (17,'bucket','green','cylinder',0.400,-0.480,0.260),
  (18,"basket","brown","box",0.810,0.015,0.300),
  (19,'sprayer','white','cylinder',0.790,0.040,0.130),
  (20,'padlock','red','box',0.820,-0.050,0.060),
 ],
 'hardware_counter': [
  (1,'clamp','blue','irregular',0.320,0.210,0.100),
  (2,'clamp','orange','irregular',0.320,0.070,0.100),
  (3,'clamp','blue','irregular',0.320,-0.070,0.100),
  (4,'clamp','orange','irregular',0.320,-0.210,0.100),
  (5,'bolt','silver','cylinder',0.460,0.200,0.090),
  (6,'bolt','silver','cylinder',0.460,0.060,0.050),
  (7,'bolt','black','cylinder',0.460,-0.080,0.050),
  (8,'file','grey','box',0.460,-0.220,0.200),
  (9,'hinge','silver','box',0.600,0.150,0.080),
  (10,'hinge','silver','box',0.600,0.000,0.080),
  (11,'hinge','black','box',0.600,-0.150,0.080),
  (12,'box','red','box',0.360,0.470,0.260),
  (13,'box','blue','box',0.360,-0.470,0.260),
  (14,'tray','grey','box',0.790,0.250,0.280),
  (15,'bucket','blue','cylinder',0.790,-0.300,0.240),
  (16,'hinge','black','box',0.780,0.270,0.080),
 ],
 'bakery': [
  (1,'cupcake','pink','cylinder',0.300,0.240,0.070),
  (2,'cupcake','white','cylinder',0.300,0.120,0.070),
  (3,'cupcake','pink','cylinder',0.300,0.000,0.070),
  (4,'cupcake','yellow','cylinder',0.300,-0.120,0.070),
  (5,'cupcake','pink','cylinder',0.300,-0.240,0.070),
  (6,'muffin','brown','cylinder',0.440,0.200,0.090),
  (7,'muffin','brown','cylinder',0.440,0.070,0.065),
  (8,'muffin','yellow','cylinder',0.440,-0.060,0.065),
  (9,'bagel','brown','torus',0.440,-0.200,0.100),
  (10,'pretzel','brown','irregular',0.580,0.160,0.110),
  (11,'scone','yellow','cylinder',0.580,0.020,0.080),
  (12,'cookie','brown','cylinder',0.580,-0.120,0.070),
  (13,'box','white','box',0.400,0.460,0.260),
  (14,'basket','brown','box',0.400,-0.460,0.280),
  (15,'tray','white','box',0.790,0.010,0.300),
  (16,'cookie','brown','cylinder',0.780,0.050,0.070),
  (17,'bagel','brown','torus',0.800,-0.060,0.100),
 ],
 'zh_wujin': [
  (1,'螺丝','银色','cylinder',0.300,0.210,0.050),
  (2,'螺丝','银色','cylinder',0.300,0.070,0.050),
  (3,'螺丝','黑色','cylinder',0.300,-0.070,0.050),
  (4,'螺丝','银色','cylinder',0.300,-0.210,0.050),
  (5,'螺丝刀','红色','cylinder',0.440,0.200,0.180),
  (6,'螺丝刀','黄色','cylinder',0.440,0.060,0.180),
  (7,'扳手','银色','irregular',0.440,-0.080,0.200),
  (8,'扳手','银色','irregular',0.440,-0.220,0.130),
  (9,'卷尺','黄色','box',0.580,0.180,0.080),
  (10,'卷尺','黑色','box',0.580,0.040,0.080),
  (11,'手套','绿色','irregular',0.580,-0.100,0.200),
  (12,'钳子','红色','irregular',0.580,-0.240,0.160),
  (13,'桶','红色','cylinder',0.400,0.470,0.260),
  (14,'盒子','灰色','box',0.400,-0.470,0.260),
  (15,'盒子','红色','box',0.780,-0.050,0.280),
  (16,'螺丝','黑色','cylinder',0.770,-0.020,0.050),
  (17,'卷尺','黄色','box',0.800,-0.090,0.080),
 ],
 'zh_bengdian': [
  (1,'菠萝包','黄色','sphere',0.310,0.220,0.110),
  (2,'菠萝包','黄色','sphere',0.310,0.080,0.080),
  (3,'菠萝包','黄色','sphere',0.310,-0.060,0.080),
  (4,'叉烧包','白色','sphere',0.310,-0.200,0.080),
  (5,'叉烧包','白色','sphere',0.450,0.180,0.080),
  (6,'老婆饼','黄色','cylinder',0.450,0.040,0.090),
  (7,'老婆饼','黄色','cylinder',0.450,-0.100,0.090),
  (8,'椰挞','白色','cylinder',0.450,-0.240,0.070),
  (9,'蛋卷','黄色','cylinder',0.590,0.150,0.120),
  (10,'马拉糕','棕色','box',0.590,0.000,0.100),
  (11,'月饼','棕色','cylinder',0.590,-0.150,0.080),
  (12,'盒子','白色','box',0.400,0.470,0.260),
  (13,'篮子','棕色','box',0.400,-0.470,0.280),
  (14,'托盘','白色','box',0.790,0.050,0.300),
  (15,'叉烧包','白色','sphere',0.780,0.090,0.080),
  (16,'蛋卷','黄色','cylinder',0.800,-0.010,0.120),
 ],
}
CONT = {'bucket','basket','box','tray','bin','bowl','桶','盒子','篮子','托盘','碗'}
def z(name, size):
    return 0.650 if name in CONT else 0.625 + size/2
if __name__ == '__main__':
    for sc, objs in S.items():
        lines = ['<?xml version="1.0" encoding="utf-8"?>', '<semantic_map frame="robot">']
        for i,n,c,sh,x,y,s in objs:
            lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z(n,s):.3f}" size="{s:.3f}"/>')
        lines.append('</semantic_map>')
        open(os.path.join(OUT, sc + '.xml'), 'w', encoding='utf-8').write('\n'.join(lines) + '\n')
    print('ok')
