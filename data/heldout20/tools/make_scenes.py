# throwaway: writes the five semantic maps (contracts §1)
import os
T = 0.625
C = {"tray", "bin", "bowl", "basket", "box", "bucket", "托盘", "盒子", "桶", "篮子", "碗"}
SHAPE = {}
def obj(i, name, color, shape, x, y, size):
    z = 0.650 if name in C else T + size / 2
    return (i, name, color, shape, x, y, round(z, 3), size)
S = {}
S["office_desk"] = [
 obj(1,"stapler","red","box",0.300,0.200,0.150),
 obj(2,"stapler","black","box",0.300,0.070,0.150),
 obj(3,"stapler","red","box",0.300,-0.050,0.150),
 obj(4,"stapler","grey","box",0.300,-0.170,0.150),
 obj(5,"notepad","yellow","box",0.440,0.200,0.076),
 obj(6,"notepad","pink","box",0.440,0.090,0.076),
 obj(7,"notepad","yellow","box",0.440,-0.020,0.076),
 obj(8,"mug","white","cylinder",0.440,-0.150,0.120),
 obj(9,"mug","white","cylinder",0.580,0.200,0.085),
 obj(10,"mug","blue","cylinder",0.580,0.070,0.085),
 obj(11,"pen","blue","cylinder",0.580,-0.050,0.140),
 obj(12,"pen","red","cylinder",0.580,-0.140,0.140),
 obj(13,"tray","black","box",0.400,0.440,0.300),
 obj(14,"tray","black","box",0.400,-0.440,0.300),
 obj(15,"bin","blue","cylinder",0.780,0.000,0.240),
 obj(16,"pen","black","cylinder",0.420,0.450,0.140),
 obj(17,"notepad","yellow","box",0.390,-0.430,0.076),
]
S["pet_aisle"] = [
 obj(1,"tin","yellow","cylinder",0.300,0.220,0.100),
 obj(2,"tin","yellow","cylinder",0.300,0.100,0.070),
 obj(3,"tin","green","cylinder",0.300,-0.020,0.070),
 obj(4,"tin","red","cylinder",0.300,-0.140,0.100),
 obj(5,"net","green","other",0.450,0.230,0.250),
 obj(6,"net","blue","other",0.450,0.080,0.250),
 obj(7,"bone","white","other",0.450,-0.060,0.150),
 obj(8,"mouse","grey","other",0.450,-0.190,0.080),
 obj(9,"rope","red","other",0.600,0.180,0.200),
 obj(10,"brush","black","other",0.600,0.050,0.180),
 obj(11,"filter","black","box",0.600,-0.090,0.120),
 obj(12,"bowl","red","cylinder",0.380,0.470,0.200),
 obj(13,"bowl","blue","cylinder",0.380,-0.450,0.200),
 obj(14,"basket","green","box",0.800,-0.050,0.280),
 obj(15,"tin","green","cylinder",0.390,-0.440,0.070),
 obj(16,"mouse","grey","other",0.810,-0.060,0.080),
]
S["veg_counter"] = [
 obj(1,"carrot","orange","cylinder",0.300,0.240,0.160),
 obj(2,"carrot","orange","cylinder",0.300,0.130,0.160),
 obj(3,"carrot","orange","cylinder",0.300,0.020,0.160),
 obj(4,"radish","red","sphere",0.300,-0.090,0.045),
 obj(5,"radish","red","sphere",0.300,-0.190,0.045),
 obj(6,"pepper","red","sphere",0.430,0.250,0.090),
 obj(7,"pepper","green","sphere",0.430,0.140,0.090),
 obj(8,"pepper","yellow","sphere",0.430,0.030,0.090),
 obj(9,"pepper","green","sphere",0.430,-0.080,0.090),
 obj(10,"shallot","purple","sphere",0.430,-0.190,0.050),
 obj(11,"parsnip","white","cylinder",0.560,0.230,0.220),
 obj(12,"parsnip","white","cylinder",0.560,0.110,0.150),
 obj(13,"eggplant","purple","cylinder",0.560,-0.010,0.200),
 obj(14,"mushroom","white","sphere",0.560,-0.130,0.050),
 obj(15,"shallot","purple","sphere",0.560,-0.230,0.050),
 obj(16,"celery","green","cylinder",0.690,0.200,0.300),
 obj(17,"corn","yellow","cylinder",0.690,0.060,0.200),
 obj(18,"basket","orange","box",0.380,0.490,0.260),
 obj(19,"bin","green","cylinder",0.400,-0.460,0.260),
 obj(20,"bowl","white","cylinder",0.800,-0.200,0.220),
 obj(21,"mushroom","white","sphere",0.800,-0.190,0.050),
 obj(22,"carrot","orange","cylinder",0.370,0.500,0.160),
]
S["zh_bangong"] = [
 obj(1,"订书机","红色","长方体",0.300,0.200,0.150),
 obj(2,"订书机","黑色","长方体",0.300,0.060,0.150),
 obj(3,"订书机","红色","长方体",0.300,-0.080,0.150),
 obj(4,"便利贴","黄色","长方体",0.300,-0.200,0.076),
 obj(5,"杯子","白色","圆柱体",0.440,0.230,0.120),
 obj(6,"杯子","白色","圆柱体",0.440,0.110,0.085),
 obj(7,"杯子","蓝色","圆柱体",0.440,-0.010,0.085),
 obj(8,"便利贴","粉色","长方体",0.440,-0.130,0.076),
 obj(9,"便利贴","黄色","长方体",0.440,-0.240,0.076),
 obj(10,"笔","蓝色","圆柱体",0.580,0.200,0.140),
 obj(11,"笔","黑色","圆柱体",0.580,0.080,0.140),
 obj(12,"笔","红色","圆柱体",0.580,-0.040,0.140),
 obj(13,"胶带","白色","圆柱体",0.580,-0.160,0.080),
 obj(14,"托盘","黑色","长方体",0.380,0.470,0.280),
 obj(15,"托盘","黑色","长方体",0.380,-0.480,0.280),
 obj(16,"盒子","白色","长方体",0.780,0.050,0.240),
 obj(17,"笔","红色","圆柱体",0.390,0.480,0.140),
 obj(18,"便利贴","黄色","长方体",0.790,0.040,0.076),
]
S["zh_huapeng"] = [
 obj(1,"种子包","红色","长方体",0.300,0.210,0.100),
 obj(2,"种子包","绿色","长方体",0.300,0.100,0.100),
 obj(3,"种子包","红色","长方体",0.300,-0.010,0.100),
 obj(4,"种子包","黄色","长方体",0.300,-0.120,0.100),
 obj(5,"铲子","绿色","其他",0.450,0.220,0.280),
 obj(6,"铲子","绿色","其他",0.450,0.080,0.200),
 obj(7,"铲子","红色","其他",0.450,-0.060,0.200),
 obj(8,"手套","黄色","其他",0.450,-0.190,0.200),
 obj(9,"花盆","橙色","圆柱体",0.600,0.200,0.160),
 obj(10,"花盆","橙色","圆柱体",0.600,0.060,0.100),
 obj(11,"花盆","白色","圆柱体",0.600,-0.070,0.100),
 obj(12,"洒水壶","绿色","其他",0.600,-0.200,0.300),
 obj(13,"桶","蓝色","圆柱体",0.380,0.480,0.260),
 obj(14,"篮子","棕色","长方体",0.380,-0.420,0.280),
 obj(15,"篮子","绿色","长方体",0.760,-0.420,0.280),
 obj(16,"手套","绿色","其他",0.390,0.490,0.180),
 obj(17,"种子包","绿色","长方体",0.770,-0.410,0.100),
]
if __name__ == "__main__":
    d = os.path.join(os.path.dirname(__file__), "..", "scenes")
    for k, objs in S.items():
        with open(os.path.join(d, k + ".xml"), "w", encoding="utf-8") as f:
            f.write('<?xml version="1.0" encoding="utf-8"?>\n<semantic_map frame="robot">\n')
            for (i, n, c, s, x, y, z, sz) in objs:
                f.write(f'  <object id="{i}" name="{n}" color="{c}" shape="{s}" x="{x:.3f}" y="{y:.3f}" z="{z:.3f}" size="{sz:.3f}"/>\n')
            f.write('</semantic_map>\n')
