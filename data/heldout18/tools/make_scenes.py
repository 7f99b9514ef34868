# throwaway: writes the five maps. objects z = 0.625 + size/2, containers z = 0.650
import os
C = {"bin","basket","tray","box","bucket","bowl","篮子","桶","盒子","托盘","碗"}
S = {}
S["sports_room"] = ("blind set 18: sports equipment room, crowded (15 loose): front row 5 cones orange/yellow/orange/blue/orange; row 2 dumbbells black big, black small, red small + 2 white shuttlecocks; row 3 stopwatch, red headband, black kneepad, white baseball, black puck. TWO GREEN BINS left (16) and right (17) at the same x; brown basket at the back (18) holding a baseball 19 and a shuttlecock 20.", [
 ("cone","orange","cone",0.300,0.260,0.150),("cone","yellow","cone",0.300,0.130,0.150),("cone","orange","cone",0.300,0.000,0.150),
 ("cone","blue","cone",0.300,-0.130,0.150),("cone","orange","cone",0.300,-0.260,0.150),
 ("dumbbell","black","cylinder",0.450,0.250,0.200),("dumbbell","black","cylinder",0.450,0.100,0.130),("dumbbell","red","cylinder",0.450,-0.040,0.130),
 ("shuttlecock","white","cone",0.450,-0.180,0.080),("shuttlecock","white","cone",0.450,-0.300,0.080),
 ("stopwatch","silver","cylinder",0.600,0.240,0.060),("headband","red","torus",0.600,0.080,0.120),("kneepad","black","box",0.600,-0.080,0.180),
 ("baseball","white","sphere",0.600,-0.230,0.075),("puck","black","cylinder",0.600,-0.360,0.076),
 ("bin","green","cylinder",0.400,0.560,0.260),("bin","green","cylinder",0.400,-0.560,0.260),("basket","brown","box",0.810,0.020,0.300),
 ("baseball","white","sphere",0.790,0.060,0.075),("shuttlecock","white","cone",0.830,-0.030,0.080)])
S["bath_shelf"] = ("blind set 18: bathroom shelf: front row 4 toothpastes white/blue/white/red; row 2 lotions white big, white small, pink small + shampoos green, yellow; row 3 yellow loofah, white floss, purple perfume, red lipstick. White tray (left front, 14), blue bucket (right, 15), white basket (back left, 16) holding a small pink lotion 17 and a floss 18.", [
 ("toothpaste","white","cylinder",0.300,0.250,0.160),("toothpaste","blue","cylinder",0.300,0.110,0.160),("toothpaste","white","cylinder",0.300,-0.030,0.160),("toothpaste","red","cylinder",0.300,-0.170,0.160),
 ("lotion","white","cylinder",0.460,0.260,0.180),("lotion","white","cylinder",0.460,0.110,0.110),("lotion","pink","cylinder",0.460,-0.030,0.110),
 ("shampoo","green","cylinder",0.460,-0.180,0.200),("shampoo","yellow","cylinder",0.460,-0.320,0.200),
 ("loofah","yellow","sphere",0.620,0.220,0.120),("floss","white","box",0.620,0.080,0.050),("perfume","purple","box",0.620,-0.060,0.090),("lipstick","red","cylinder",0.620,-0.200,0.070),
 ("tray","white","box",0.330,0.540,0.240),("bucket","blue","cylinder",0.420,-0.560,0.260),("basket","white","box",0.790,0.250,0.260),
 ("lotion","pink","cylinder",0.780,0.280,0.110),("floss","white","box",0.800,0.220,0.050)])
S["chem_lab"] = ("blind set 18: school chemistry lab bench: front row beakers big blue, small blue, small green, big green; row 2 flasks green/green/yellow, black goggles, red magnet; row 3 blue burner, silver spatula, black dropper. White tray (left, 13), yellow bin (right, 14), black box (back right, 15) holding a red magnet 16 and a spatula 17.", [
 ("beaker","blue","cylinder",0.300,0.230,0.120),("beaker","blue","cylinder",0.300,0.090,0.080),("beaker","green","cylinder",0.300,-0.050,0.080),("beaker","green","cylinder",0.300,-0.190,0.120),
 ("flask","green","cone",0.460,0.250,0.150),("flask","green","cone",0.460,0.100,0.150),("flask","yellow","cone",0.460,-0.050,0.150),
 ("goggles","black","box",0.460,-0.200,0.160),("magnet","red","box",0.460,-0.330,0.060),
 ("burner","blue","cylinder",0.620,0.200,0.100),("spatula","silver","box",0.620,0.040,0.150),("dropper","black","cylinder",0.620,-0.120,0.090),
 ("tray","white","box",0.350,0.560,0.260),("bin","yellow","cylinder",0.380,-0.580,0.240),("box","black","box",0.800,-0.150,0.260),
 ("magnet","red","box",0.790,-0.180,0.060),("spatula","silver","box",0.820,-0.110,0.150)])
S["zh_tiyu"] = ("blind set 18: 体育器材室: 前排乒乓球 白/橙/白/白/橙; 第二排哑铃 黑大/黑小/红小 + 蓝跳绳; 第三排球拍 红/蓝, 红毽子, 黑护腕. 蓝篮子 (左 14), 蓝桶 (右 15), 黄盒子 (后 16, 里面有白乒乓球 17 和绿毽子 18).", [
 ("乒乓球","白色","球形",0.300,0.250,0.040),("乒乓球","橙色","球形",0.300,0.130,0.040),("乒乓球","白色","球形",0.300,0.010,0.040),("乒乓球","白色","球形",0.300,-0.110,0.040),("乒乓球","橙色","球形",0.300,-0.230,0.040),
 ("哑铃","黑色","圆柱",0.450,0.240,0.220),("哑铃","黑色","圆柱",0.450,0.080,0.140),("哑铃","红色","圆柱",0.450,-0.070,0.140),("跳绳","蓝色","圆环",0.450,-0.240,0.200),
 ("球拍","红色","扁平",0.610,0.200,0.300),("球拍","蓝色","扁平",0.610,0.000,0.300),("毽子","红色","锥形",0.610,-0.180,0.070),("护腕","黑色","圆环",0.610,-0.300,0.080),
 ("篮子","蓝色","方形",0.380,0.560,0.280),("桶","蓝色","圆柱",0.400,-0.560,0.260),("盒子","黄色","方形",0.800,0.100,0.260),
 ("乒乓球","白色","球形",0.790,0.130,0.040),("毽子","绿色","锥形",0.820,0.060,0.070)])
S["zh_huaxue"] = ("blind set 18: 化学实验室: 前排试管 红/蓝/红/绿/红; 第二排烧杯 白大/白小/蓝小 + 白酒精灯; 第三排白量筒, 黑滴管, 黄护目镜, 红磁铁. 两个白托盘 左 (14) 右 (15) 同一x; 绿桶 (后 16, 里面有蓝试管 17 和黑滴管 18).", [
 ("试管","红色","圆柱",0.300,0.260,0.150),("试管","蓝色","圆柱",0.300,0.140,0.150),("试管","红色","圆柱",0.300,0.020,0.150),("试管","绿色","圆柱",0.300,-0.100,0.150),("试管","红色","圆柱",0.300,-0.220,0.150),
 ("烧杯","白色","圆柱",0.460,0.240,0.130),("烧杯","白色","圆柱",0.460,0.090,0.080),("烧杯","蓝色","圆柱",0.460,-0.050,0.080),("酒精灯","白色","圆柱",0.460,-0.200,0.100),
 ("量筒","白色","圆柱",0.620,0.220,0.200),("滴管","黑色","圆柱",0.620,0.060,0.090),("护目镜","黄色","方形",0.620,-0.100,0.160),("磁铁","红色","方形",0.620,-0.250,0.060),
 ("托盘","白色","方形",0.330,0.560,0.240),("托盘","白色","方形",0.330,-0.560,0.240),("桶","绿色","圆柱",0.800,0.150,0.260),
 ("试管","蓝色","圆柱",0.790,0.180,0.150),("滴管","黑色","圆柱",0.810,0.110,0.090)])
for n,(cm,objs) in S.items():
    L=['<?xml version="1.0" encoding="utf-8"?>', f'<!-- {cm} -->', '<semantic_map frame="robot">']
    for i,(nm,c,sh,x,y,s) in enumerate(objs,1):
        z = 0.650 if nm in C else 0.625+s/2
        L.append(f'  <object id="{i}" name="{nm}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
    L.append('</semantic_map>')
    open(os.path.join(os.path.dirname(__file__),'..','scenes',n+'.xml'),'w').write('\n'.join(L)+'\n')
