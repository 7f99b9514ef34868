# throwaway: writes the five semantic maps (contracts §1). Loose objects z = 0.625 + size/2, containers z = 0.650.
import os
T = 0.625
S = {}
def o(i, n, c, sh, x, y, s, cont=False):
    z = 0.650 if cont else T + s / 2
    return (i, n, c, sh, x, y, z, s)

S['supply_room'] = ("blind set 21: hospital supply room, crowded (16 loose). Front row 5 ampoules; row 2 syringes big/small white, small blue, scalpel; row 3 two white swabs, yellow tourniquet, black stethoscope, grey splint; row 4 lancets blue/red. TWO WHITE BINS front left (17) and front right (18); blue tray back left (19) holding a white ampoule 20 and a white swab 21; yellow box back right (22).", [
 o(1,'ampoule','blue','cylinder',0.280,0.260,0.060), o(2,'ampoule','white','cylinder',0.280,0.130,0.060),
 o(3,'ampoule','blue','cylinder',0.280,0.000,0.060), o(4,'ampoule','yellow','cylinder',0.280,-0.130,0.060),
 o(5,'ampoule','white','cylinder',0.280,-0.260,0.060),
 o(6,'syringe','white','cylinder',0.430,0.230,0.160), o(7,'syringe','white','cylinder',0.430,0.090,0.100),
 o(8,'syringe','blue','cylinder',0.430,-0.050,0.100), o(9,'scalpel','silver','box',0.430,-0.200,0.140),
 o(10,'swab','white','cylinder',0.580,0.240,0.080), o(11,'swab','white','cylinder',0.580,0.110,0.080),
 o(12,'tourniquet','yellow','box',0.580,-0.020,0.200), o(13,'stethoscope','black','box',0.580,-0.160,0.250),
 o(14,'splint','grey','box',0.580,-0.310,0.220),
 o(15,'lancet','blue','box',0.720,0.100,0.050), o(16,'lancet','red','box',0.720,-0.050,0.050),
 o(17,'bin','white','cylinder',0.350,0.560,0.260,True), o(18,'bin','white','cylinder',0.350,-0.580,0.260,True),
 o(19,'tray','blue','box',0.760,0.450,0.300,True), o(20,'ampoule','white','cylinder',0.730,0.420,0.060),
 o(21,'swab','white','cylinder',0.800,0.500,0.080), o(22,'box','yellow','box',0.790,-0.450,0.260,True)])

S['solder_bench'] = ("blind set 21: electronics workbench. Front row 4 diodes red/black/red/red (even); row 2 relays big blue, small blue, small black + red probe; row 3 two black transistors, silver solder, blue potentiometer. TWO BLACK BOXES on the left, front (13) and back (14), same y; red box front right (15); grey tray back right (16) holding a red diode 17 and a black transistor 18.", [
 o(1,'diode','red','cylinder',0.300,0.210,0.050), o(2,'diode','black','cylinder',0.300,0.070,0.050),
 o(3,'diode','red','cylinder',0.300,-0.070,0.050), o(4,'diode','red','cylinder',0.300,-0.210,0.050),
 o(5,'relay','blue','box',0.460,0.230,0.080), o(6,'relay','blue','box',0.460,0.090,0.050),
 o(7,'relay','black','box',0.460,-0.050,0.050), o(8,'probe','red','cylinder',0.460,-0.200,0.150),
 o(9,'transistor','black','box',0.620,0.200,0.040), o(10,'transistor','black','box',0.620,0.050,0.040),
 o(11,'solder','silver','cylinder',0.620,-0.100,0.090), o(12,'potentiometer','blue','cylinder',0.620,-0.250,0.060),
 o(13,'box','black','box',0.360,0.510,0.220,True), o(14,'box','black','box',0.720,0.510,0.220,True),
 o(15,'box','red','box',0.380,-0.520,0.240,True), o(16,'tray','grey','box',0.790,-0.400,0.280,True),
 o(17,'diode','red','cylinder',0.770,-0.380,0.050), o(18,'transistor','black','box',0.820,-0.430,0.040)])

S['fruit_baskets'] = ("blind set 21: fruit market. Front row 3 tangerines (orange) + an orange; row 2 quinces big yellow, small yellow, small green + orange loquat; row 3 starfruit yellow, starfruit green, yellow pomelo. TWO BROWN BASKETS front left (12, holding a tangerine 15 and a small yellow quince 16) and front right (13, empty); green basket at the back (14) holding an orange 17.", [
 o(1,'tangerine','orange','sphere',0.300,0.200,0.070), o(2,'tangerine','orange','sphere',0.300,0.060,0.070),
 o(3,'tangerine','orange','sphere',0.300,-0.080,0.070), o(4,'orange','orange','sphere',0.300,-0.230,0.085),
 o(5,'quince','yellow','sphere',0.450,0.220,0.110), o(6,'quince','yellow','sphere',0.450,0.080,0.075),
 o(7,'quince','green','sphere',0.450,-0.060,0.075), o(8,'loquat','orange','sphere',0.450,-0.200,0.050),
 o(9,'starfruit','yellow','box',0.600,0.150,0.100), o(10,'starfruit','green','box',0.600,0.000,0.100),
 o(11,'pomelo','yellow','sphere',0.600,-0.180,0.150),
 o(12,'basket','brown','box',0.380,0.560,0.300,True), o(13,'basket','brown','box',0.380,-0.560,0.300,True),
 o(14,'basket','green','box',0.800,0.020,0.300,True),
 o(15,'tangerine','orange','sphere',0.350,0.520,0.070), o(16,'quince','yellow','sphere',0.420,0.600,0.075),
 o(17,'orange','orange','sphere',0.800,0.050,0.085)])

S['zh_zhiliaoshi'] = ("blind set 21: 治疗室 (Chinese values). Front row 5 药瓶 白/棕/白/白/棕; row 2 注射器 大白/小白/小蓝 + 白棉签; row 3 口罩 蓝/绿, 白体温计, 银镊子. TWO WHITE 托盘 front left (14) and front right (15); 蓝盒子 back left (16) holding a 白药瓶 18 and a 白棉签 19; 黄桶 back right (17).", [
 o(1,'药瓶','白色','圆柱体',0.300,0.240,0.070), o(2,'药瓶','棕色','圆柱体',0.300,0.120,0.070),
 o(3,'药瓶','白色','圆柱体',0.300,0.000,0.070), o(4,'药瓶','白色','圆柱体',0.300,-0.120,0.070),
 o(5,'药瓶','棕色','圆柱体',0.300,-0.240,0.070),
 o(6,'注射器','白色','圆柱体',0.450,0.220,0.150), o(7,'注射器','白色','圆柱体',0.450,0.080,0.090),
 o(8,'注射器','蓝色','圆柱体',0.450,-0.060,0.090), o(9,'棉签','白色','圆柱体',0.450,-0.200,0.080),
 o(10,'口罩','蓝色','长方体',0.600,0.180,0.160), o(11,'口罩','绿色','长方体',0.600,0.030,0.160),
 o(12,'体温计','白色','圆柱体',0.600,-0.110,0.120), o(13,'镊子','银色','长方体',0.600,-0.250,0.120),
 o(14,'托盘','白色','长方体',0.360,0.560,0.280,True), o(15,'托盘','白色','长方体',0.360,-0.560,0.280,True),
 o(16,'盒子','蓝色','长方体',0.780,0.380,0.260,True), o(17,'桶','黄色','圆柱体',0.780,-0.380,0.260,True),
 o(18,'药瓶','白色','圆柱体',0.760,0.360,0.070), o(19,'棉签','白色','圆柱体',0.810,0.410,0.080)])

S['zh_qipai'] = ("blind set 21: 棋牌桌 (Chinese values). Front row 5 棋子 红/黑/红/红/黑; row 2 扑克牌 红/蓝, 沙漏 大黄/小黄; row 3 筹码 绿/绿/白. 黑碗 front left (13) holding a 红棋子 17 and a 黑棋子 18; 绿托盘 front right (14); TWO RED 盒子 at the back, left (15) and right (16).", [
 o(1,'棋子','红色','圆柱体',0.300,0.240,0.040), o(2,'棋子','黑色','圆柱体',0.300,0.120,0.040),
 o(3,'棋子','红色','圆柱体',0.300,0.000,0.040), o(4,'棋子','红色','圆柱体',0.300,-0.120,0.040),
 o(5,'棋子','黑色','圆柱体',0.300,-0.240,0.040),
 o(6,'扑克牌','红色','长方体',0.450,0.200,0.090), o(7,'扑克牌','蓝色','长方体',0.450,0.050,0.090),
 o(8,'沙漏','黄色','圆柱体',0.450,-0.100,0.140), o(9,'沙漏','黄色','圆柱体',0.450,-0.250,0.090),
 o(10,'筹码','绿色','圆柱体',0.600,0.150,0.040), o(11,'筹码','绿色','圆柱体',0.600,0.000,0.040),
 o(12,'筹码','白色','圆柱体',0.600,-0.150,0.040),
 o(13,'碗','黑色','圆柱体',0.320,0.560,0.200,True), o(14,'托盘','绿色','长方体',0.360,-0.560,0.280,True),
 o(15,'盒子','红色','长方体',0.780,0.400,0.240,True), o(16,'盒子','红色','长方体',0.780,-0.400,0.240,True),
 o(17,'棋子','红色','圆柱体',0.300,0.580,0.040), o(18,'棋子','黑色','圆柱体',0.340,0.530,0.040)])

for name, (cmt, objs) in S.items():
    L = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- {cmt} -->', '<semantic_map frame="robot">']
    for (i, n, c, sh, x, y, z, s) in objs:
        L.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
    L.append('</semantic_map>')
    open(f'scenes/{name}.xml', 'w', encoding='utf-8').write('\n'.join(L) + '\n')
print('ok')
