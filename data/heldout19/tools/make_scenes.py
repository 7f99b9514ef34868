# throwaway: writes the five maps (objects at z = 0.625 + size/2, containers at z = 0.650)
import os
CONT = {"basket","box","bowl","bucket","tray","bin","篮子","盒子","碗","桶","托盘"}
S = {}
S["pantry"] = ("blind set 19: home pantry / baking, crowded (16 loose): front row 5 jars white/red/white/blue/white; row 2 cookie cutters red big, red small, green small, yellow big + whisks big/small; row 3 flour big, red oven mitt, sieve, white timer, flour small. black tray (left), brown basket (right), white bowl (back) holding a small green cutter 20 and a red jar 21", [
 ("jar","white","cylinder",0.320,0.260,0.100),("jar","red","cylinder",0.320,0.140,0.100),
 ("jar","white","cylinder",0.320,0.020,0.100),("jar","blue","cylinder",0.320,-0.100,0.100),
 ("jar","white","cylinder",0.320,-0.220,0.100),
 ("cutter","red","star",0.470,0.280,0.090),("cutter","red","star",0.470,0.170,0.055),
 ("cutter","green","star",0.470,0.070,0.055),("cutter","yellow","star",0.470,-0.030,0.090),
 ("whisk","silver","cylinder",0.470,-0.160,0.300),("whisk","silver","cylinder",0.470,-0.300,0.200),
 ("flour","white","box",0.620,0.250,0.220),("mitt","red","box",0.620,0.090,0.180),
 ("sieve","silver","cylinder",0.620,-0.060,0.200),("timer","white","cylinder",0.620,-0.190,0.070),
 ("flour","white","box",0.620,-0.310,0.150),
 ("tray","black","box",0.400,0.560,0.320),("basket","brown","box",0.380,-0.570,0.300),
 ("bowl","white","cylinder",0.840,0.080,0.260),
 ("cutter","green","star",0.820,0.110,0.055),("jar","red","cylinder",0.860,0.040,0.100)])
S["sewing_corner"] = ("blind set 19: sewing corner: front row 6 spools red/white/black/red/white/red; row 2 buttons blue big, blue small, black small, blue small + red pincushion + silver thimble; row 3 silver scissors, black zipper, white bobbin. TWO YELLOW BOXES left (16) and right (17) at the same x; green basket at the back (18) holding a white spool 19 and a small black button 20", [
 ("spool","red","cylinder",0.330,0.240,0.060),("spool","white","cylinder",0.330,0.130,0.060),
 ("spool","black","cylinder",0.330,0.020,0.060),("spool","red","cylinder",0.330,-0.090,0.060),
 ("spool","white","cylinder",0.330,-0.200,0.060),("spool","red","cylinder",0.330,-0.310,0.060),
 ("button","blue","cylinder",0.480,0.250,0.045),("button","blue","cylinder",0.480,0.150,0.025),
 ("button","black","cylinder",0.480,0.060,0.025),("button","blue","cylinder",0.480,-0.030,0.025),
 ("pincushion","red","sphere",0.480,-0.160,0.100),("thimble","silver","cylinder",0.480,-0.280,0.030),
 ("scissors","silver","box",0.630,0.200,0.180),("zipper","black","box",0.630,0.020,0.200),
 ("bobbin","white","cylinder",0.630,-0.150,0.035),
 ("box","yellow","box",0.420,0.550,0.260),("box","yellow","box",0.420,-0.560,0.260),
 ("basket","green","box",0.850,0.100,0.300),
 ("spool","white","cylinder",0.830,0.130,0.060),("button","black","cylinder",0.870,0.060,0.025)])
S["toy_room"] = ("blind set 19: children's toy room: front row 5 blocks red/blue/red/yellow/red; row 2 cars red big, red small, green small + big pink doll; row 3 dolls pink small, yellow small, balls blue big, blue small, red small. blue bucket (left), red bucket (right), white box (back) holding a green block 18 and a small blue car 19", [
 ("block","red","cube",0.310,0.250,0.050),("block","blue","cube",0.310,0.150,0.050),
 ("block","red","cube",0.310,0.050,0.050),("block","yellow","cube",0.310,-0.050,0.050),
 ("block","red","cube",0.310,-0.150,0.050),
 ("car","red","box",0.460,0.250,0.160),("car","red","box",0.460,0.090,0.100),
 ("car","green","box",0.460,-0.050,0.100),("doll","pink","box",0.460,-0.200,0.260),
 ("doll","pink","box",0.620,0.220,0.170),("doll","yellow","box",0.620,0.060,0.170),
 ("ball","blue","sphere",0.620,-0.100,0.150),("ball","blue","sphere",0.620,-0.230,0.070),
 ("ball","red","sphere",0.620,-0.340,0.070),
 ("bucket","blue","cylinder",0.400,0.560,0.260),("bucket","red","cylinder",0.410,-0.570,0.260),
 ("box","white","box",0.850,0.050,0.320),
 ("block","green","cube",0.830,0.080,0.050),("car","blue","box",0.880,0.000,0.100)])
S["zh_hongbei"] = ("blind set 19: 烘焙角: 前排饼干模 红/绿/红/红/黄; 二排擀面杖 大/小, 打蛋器, 曲奇 棕/白; 三排罐子 白大/白小/蓝小, 面粉; 黑色托盘(左), 白色碗(右), 棕色篮子(后, 里面一块棕色曲奇和一个绿色饼干模)", [
 ("饼干模","红色","星形",0.340,0.230,0.060),("饼干模","绿色","星形",0.340,0.120,0.060),
 ("饼干模","红色","星形",0.340,0.010,0.060),("饼干模","红色","星形",0.340,-0.100,0.060),
 ("饼干模","黄色","星形",0.340,-0.210,0.060),
 ("擀面杖","棕色","圆柱",0.490,0.240,0.300),("擀面杖","棕色","圆柱",0.490,0.080,0.200),
 ("打蛋器","银色","圆柱",0.490,-0.080,0.250),("曲奇","棕色","圆柱",0.490,-0.200,0.050),
 ("曲奇","白色","圆柱",0.490,-0.300,0.050),
 ("罐子","白色","圆柱",0.640,0.200,0.140),("罐子","白色","圆柱",0.640,0.050,0.090),
 ("罐子","蓝色","圆柱",0.640,-0.100,0.090),("面粉","白色","箱形",0.640,-0.260,0.200),
 ("托盘","黑色","箱形",0.410,0.570,0.320),("碗","白色","圆柱",0.400,-0.560,0.240),
 ("篮子","棕色","箱形",0.860,0.060,0.300),
 ("曲奇","棕色","圆柱",0.840,0.090,0.050),("饼干模","绿色","星形",0.880,0.020,0.060)])
S["zh_shuiguodang"] = ("blind set 19: 水果档: 前排杨桃 黄/青/黄/黄/青; 二排百香果 紫/紫/黄, 枇杷 橙×2, 橙子; 三排释迦 大/小, 龙眼×2; 绿色篮子(左), 红色篮子(右), 橙色盒子(后, 里面一颗龙眼和一个枇杷)", [
 ("杨桃","黄色","椭球",0.330,0.250,0.110),("杨桃","绿色","椭球",0.330,0.130,0.110),
 ("杨桃","黄色","椭球",0.330,0.010,0.110),("杨桃","黄色","椭球",0.330,-0.110,0.110),
 ("杨桃","绿色","椭球",0.330,-0.230,0.110),
 ("百香果","紫色","球形",0.480,0.240,0.070),("百香果","紫色","球形",0.480,0.130,0.070),
 ("百香果","黄色","球形",0.480,0.020,0.070),("枇杷","橙色","椭球",0.480,-0.100,0.050),
 ("枇杷","橙色","椭球",0.480,-0.200,0.050),("橙子","橙色","球形",0.480,-0.310,0.080),
 ("释迦","绿色","球形",0.640,0.180,0.120),("释迦","绿色","球形",0.640,0.030,0.085),
 ("龙眼","棕色","球形",0.640,-0.120,0.040),("龙眼","棕色","球形",0.640,-0.220,0.040),
 ("篮子","绿色","箱形",0.400,0.560,0.280),("篮子","红色","箱形",0.420,-0.570,0.280),
 ("盒子","橙色","箱形",0.850,0.060,0.260),
 ("龙眼","棕色","球形",0.830,0.080,0.040),("枇杷","橙色","椭球",0.870,0.030,0.050)])
here = os.path.dirname(os.path.abspath(__file__))
for name, (comment, objs) in S.items():
    lines = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- {comment} -->', '<semantic_map frame="robot">']
    for i, (n, c, sh, x, y, s) in enumerate(objs, 1):
        z = 0.650 if n in CONT else 0.625 + s / 2
        lines.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
    lines.append('</semantic_map>')
    open(os.path.join(here, "..", "scenes", name + ".xml"), "w", encoding="utf-8").write("\n".join(lines) + "\n")
print("ok")
