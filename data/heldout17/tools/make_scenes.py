# throwaway: writes the five maps (objects z = 0.625 + size/2, containers z = 0.650)
import os
T = 0.625
C = {"basket", "box", "bin", "tray", "bowl", "bucket", "篮子", "盒子", "垃圾桶", "托盘", "碗", "桶"}
S = {
"greengrocer": ("en", "market stall: front row of 5 chilies, nectarines/guavas, plantains/lettuce/artichoke, cauliflower and ginger at the back; brown basket left, white basket right, red bowl back right with a chili inside", [
 (1,"chili","red","cylinder",0.30,0.24,0.070),(2,"chili","green","cylinder",0.30,0.12,0.070),
 (3,"chili","red","cylinder",0.30,0.00,0.070),(4,"chili","red","cylinder",0.30,-0.12,0.070),
 (5,"chili","yellow","cylinder",0.30,-0.24,0.070),
 (6,"nectarine","red","sphere",0.45,0.24,0.085),(7,"nectarine","red","sphere",0.45,0.12,0.060),
 (8,"nectarine","yellow","sphere",0.45,0.00,0.060),(9,"guava","green","sphere",0.45,-0.13,0.075),
 (10,"guava","green","sphere",0.45,-0.26,0.075),
 (11,"plantain","yellow","cylinder",0.60,0.22,0.200),(12,"plantain","green","cylinder",0.60,0.00,0.200),
 (13,"lettuce","green","sphere",0.60,-0.20,0.180),(14,"artichoke","green","sphere",0.60,-0.38,0.100),
 (15,"cauliflower","white","sphere",0.79,0.26,0.160),(16,"ginger","brown","box",0.79,0.06,0.090),
 (17,"basket","brown","box",0.40,0.56,0.280),(18,"basket","white","box",0.40,-0.56,0.280),
 (19,"bowl","red","cylinder",0.82,-0.18,0.220),(20,"chili","red","cylinder",0.81,-0.16,0.070)]),
"picnic_blanket": ("en", "picnic blanket: front row of 4 napkins + small cheese, sandwiches big/small/small + big cheese, thermoses red/silver + baguette; two white trays (front left, back right), brown basket back left with a white napkin inside", [
 (1,"napkin","red","box",0.32,0.20,0.120),(2,"napkin","white","box",0.32,0.07,0.120),
 (3,"napkin","red","box",0.32,-0.06,0.120),(4,"napkin","blue","box",0.32,-0.19,0.120),
 (5,"cheese","yellow","box",0.32,-0.33,0.060),
 (6,"sandwich","white","box",0.48,0.22,0.140),(7,"sandwich","white","box",0.48,0.06,0.090),
 (8,"sandwich","white","box",0.48,-0.07,0.090),(9,"cheese","yellow","box",0.48,-0.22,0.100),
 (10,"thermos","red","cylinder",0.68,0.17,0.150),(11,"thermos","silver","cylinder",0.68,0.02,0.150),
 (12,"baguette","brown","cylinder",0.68,-0.24,0.280),
 (13,"tray","white","box",0.36,0.52,0.280),(14,"tray","white","box",0.72,-0.54,0.280),
 (15,"basket","brown","box",0.86,0.32,0.300),(16,"napkin","white","box",0.85,0.31,0.120)]),
"tackle_box": ("en", "fishing tackle: front row of 5 bobbers (red, white, red, white, red), sinkers big/small/small + green and silver lures, reels big/small + yellow lure; two green boxes on the left (front 14, back 15, same y), blue bucket right with a silver lure and a red bobber inside", [
 (1,"bobber","red","sphere",0.30,0.24,0.050),(2,"bobber","white","sphere",0.30,0.12,0.050),
 (3,"bobber","red","sphere",0.30,0.00,0.050),(4,"bobber","white","sphere",0.30,-0.12,0.050),
 (5,"bobber","red","sphere",0.30,-0.24,0.050),
 (6,"sinker","grey","sphere",0.46,0.20,0.050),(7,"sinker","grey","sphere",0.46,0.10,0.030),
 (8,"sinker","grey","sphere",0.46,0.00,0.030),(9,"lure","green","cylinder",0.46,-0.13,0.090),
 (10,"lure","silver","cylinder",0.46,-0.26,0.090),
 (11,"reel","black","cylinder",0.62,0.18,0.120),(12,"reel","black","cylinder",0.62,0.02,0.080),
 (13,"lure","yellow","cylinder",0.62,-0.13,0.090),
 (14,"box","green","box",0.36,0.50,0.260),(15,"box","green","box",0.72,0.50,0.260),
 (16,"bucket","blue","cylinder",0.55,-0.52,0.240),
 (17,"lure","silver","cylinder",0.56,-0.50,0.090),(18,"bobber","red","sphere",0.52,-0.55,0.050)]),
"zh_caishichang": ("zh", "菜市场: 前排莲雾 红×3 + 芭乐 绿×2; 二排马铃薯 大/小/小 + 地瓜 红/紫; 三排木瓜 橙/绿 + 高丽菜; 棕色篮子(左), 红色篮子(右, 里面一颗小马铃薯), 白色桶(后, 里面一颗莲雾)", [
 (1,"莲雾","红色","球形",0.30,0.24,0.070),(2,"莲雾","红色","球形",0.30,0.12,0.070),
 (3,"莲雾","红色","球形",0.30,0.00,0.070),(4,"芭乐","绿色","球形",0.30,-0.13,0.080),
 (5,"芭乐","绿色","球形",0.30,-0.26,0.080),
 (6,"马铃薯","黄色","球形",0.46,0.22,0.110),(7,"马铃薯","黄色","球形",0.46,0.09,0.070),
 (8,"马铃薯","黄色","球形",0.46,-0.02,0.070),(9,"地瓜","红色","椭球",0.46,-0.17,0.140),
 (10,"地瓜","紫色","椭球",0.46,-0.32,0.140),
 (11,"木瓜","橙色","椭球",0.63,0.18,0.180),(12,"木瓜","绿色","椭球",0.63,-0.02,0.180),
 (13,"高丽菜","绿色","球形",0.63,-0.24,0.200),
 (14,"篮子","棕色","箱形",0.38,0.56,0.280),(15,"篮子","红色","箱形",0.38,-0.58,0.280),
 (16,"桶","白色","圆柱",0.85,0.08,0.240),
 (17,"马铃薯","黄色","球形",0.40,-0.56,0.070),(18,"莲雾","红色","球形",0.84,0.10,0.070)]),
"zh_yecandian": ("zh", "野餐垫: 前排饭团 白/白/白/黑; 二排三明治 大/小 + 蓝便当; 三排水壶 蓝/红 + 纸杯 白×2; 蓝色盒子左右各一, 灰色垃圾桶在后面(里面有白纸巾)", [
 (1,"饭团","白色","球形",0.32,0.22,0.080),(2,"饭团","白色","球形",0.32,0.10,0.080),
 (3,"饭团","白色","球形",0.32,-0.02,0.080),(4,"饭团","黑色","球形",0.32,-0.14,0.080),
 (5,"三明治","白色","箱形",0.48,0.20,0.140),(6,"三明治","白色","箱形",0.48,0.04,0.090),
 (7,"便当","蓝色","箱形",0.48,-0.14,0.180),
 (8,"水壶","蓝色","圆柱",0.66,0.18,0.150),(9,"水壶","红色","圆柱",0.66,0.00,0.150),
 (10,"纸杯","白色","圆柱",0.66,-0.16,0.080),(11,"纸杯","白色","圆柱",0.66,-0.28,0.080),
 (12,"盒子","蓝色","箱形",0.38,0.54,0.260),(13,"盒子","蓝色","箱形",0.38,-0.54,0.260),
 (14,"垃圾桶","灰色","圆柱",0.88,0.02,0.240),(15,"纸巾","白色","箱形",0.87,0.04,0.100)]),
}
def main():
    d = os.path.join(os.path.dirname(__file__), "..", "scenes")
    for n, (lang, desc, objs) in S.items():
        L = ['<?xml version="1.0" encoding="utf-8"?>', f"<!-- blind set 17: {desc} -->", '<semantic_map frame="robot">']
        for (i, nm, c, sh, x, y, s) in objs:
            z = 0.650 if nm in C else T + s / 2
            L.append(f'  <object id="{i}" name="{nm}" color="{c}" shape="{sh}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
        L.append("</semantic_map>")
        open(os.path.join(d, n + ".xml"), "w", encoding="utf-8").write("\n".join(L) + "\n")
if __name__ == "__main__":
    main()
