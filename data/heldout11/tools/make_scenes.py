# writes the five maps: objects at z = 0.625 + size/2, containers at z = 0.650
import os
T=0.625
CONT={'basket','box','bin','bucket','tray','bowl','盒子','碗','托盘','篮子','桶','垃圾桶'}
S={
'laundry':('Laundry table: front row of 5 socks (purple, white, purple, teal, white); row 2 pegs yellow big/yellow small/pink small, gloves black, maroon; row 3 white shirt, turquoise scarf, gold button. Two WHITE baskets, left front (14) and right front (15); grey bucket at the back (16) holding a purple sock (17).',[
 (1,'sock','purple','box',.300,.260,.120),(2,'sock','white','box',.300,.130,.120),(3,'sock','purple','box',.300,.000,.120),
 (4,'sock','teal','box',.300,-.130,.120),(5,'sock','white','box',.300,-.260,.120),
 (6,'peg','yellow','box',.450,.240,.080),(7,'peg','yellow','box',.450,.120,.050),(8,'peg','pink','box',.450,.000,.050),
 (9,'glove','black','box',.450,-.140,.200),(10,'glove','maroon','box',.450,-.300,.200),
 (11,'shirt','white','box',.620,.200,.300),(12,'scarf','turquoise','box',.620,-.050,.250),(13,'button','gold','cylinder',.620,-.240,.040),
 (14,'basket','white','box',.350,.580,.300),(15,'basket','white','box',.350,-.600,.300),(16,'bucket','grey','cylinder',.840,.020,.240),
 (17,'sock','purple','box',.830,.040,.120)]),
'medicine':('Medicine cabinet, crowded (16 loose): front row bottles brown big, brown small, white, brown small, orange; row 2 tubes white/red/white, silver thermometer, beige bandages big/small; row 3 pink plasters x2, blue syringe, silver tweezers, green jar. Orange box (left), yellow bin (right), silver tray (back) holding a red tube (20) and a white bottle (21).',[
 (1,'bottle','brown','cylinder',.280,.300,.120),(2,'bottle','brown','cylinder',.280,.180,.080),(3,'bottle','white','cylinder',.280,.060,.080),
 (4,'bottle','brown','cylinder',.280,-.060,.080),(5,'bottle','orange','cylinder',.280,-.180,.080),
 (6,'tube','white','cylinder',.420,.280,.140),(7,'tube','red','cylinder',.420,.160,.140),(8,'tube','white','cylinder',.420,.040,.140),
 (9,'thermometer','silver','cylinder',.420,-.100,.130),(10,'bandage','beige','cylinder',.420,-.240,.100),(11,'bandage','beige','cylinder',.420,-.360,.060),
 (12,'plaster','pink','box',.580,.250,.070),(13,'plaster','pink','box',.580,.120,.070),(14,'syringe','blue','cylinder',.580,-.020,.120),
 (15,'tweezers','silver','box',.580,-.160,.100),(16,'jar','green','cylinder',.580,-.300,.090),
 (17,'box','orange','box',.320,.600,.240),(18,'bin','yellow','cylinder',.340,-.580,.240),(19,'tray','silver','box',.800,.100,.300),
 (20,'tube','red','cylinder',.780,.140,.140),(21,'bottle','white','cylinder',.820,.050,.080)]),
'potting':('Garden potting bench: front row bulbs brown big, brown small, purple small, brown small; row 2 trowels green, orange, radishes red, white; row 3 pinecone, white label, green seedling. Two BLACK trays on the left, front (12, a small brown bulb 13 inside) and back (14); orange bucket on the right (15).',[
 (1,'bulb','brown','sphere',.300,.220,.070),(2,'bulb','brown','sphere',.300,.100,.045),(3,'bulb','purple','sphere',.300,-.020,.045),(4,'bulb','brown','sphere',.300,-.140,.045),
 (5,'trowel','green','box',.460,.240,.250),(6,'trowel','orange','box',.460,.040,.250),(7,'radish','red','sphere',.460,-.120,.050),(8,'radish','white','sphere',.460,-.240,.050),
 (9,'pinecone','brown','sphere',.620,.180,.090),(10,'label','white','box',.620,.020,.080),(11,'seedling','green','cylinder',.620,-.140,.120),
 (12,'tray','black','box',.350,.580,.300),(13,'bulb','brown','sphere',.360,.560,.045),(14,'tray','black','box',.760,.520,.300),(15,'bucket','orange','cylinder',.400,-.560,.260)]),
'zh_shougong':('儿童手工桌: 前排蜡笔 红/紫/绿/红/红; 第二排纽扣 金大/金小/粉小 + 胶棒 白/紫; 第三排毛线球 粉大/粉小/蓝小 + 黄剪刀. 粉盒子(左) 蓝盒子(右) 白碗(后, 里面有粉纽扣 18 和绿蜡笔 19).',[
 (1,'蜡笔','红色','圆柱',.300,.270,.090),(2,'蜡笔','紫色','圆柱',.300,.150,.090),(3,'蜡笔','绿色','圆柱',.300,.030,.090),(4,'蜡笔','红色','圆柱',.300,-.090,.090),(5,'蜡笔','红色','圆柱',.300,-.210,.090),
 (6,'纽扣','金色','圆柱',.450,.250,.050),(7,'纽扣','金色','圆柱',.450,.130,.030),(8,'纽扣','粉色','圆柱',.450,.010,.030),(9,'胶棒','白色','圆柱',.450,-.120,.100),(10,'胶棒','紫色','圆柱',.450,-.240,.100),
 (11,'毛线球','粉色','球形',.600,.200,.100),(12,'毛线球','粉色','球形',.600,.050,.070),(13,'毛线球','蓝色','球形',.600,-.100,.070),(14,'剪刀','黄色','方形',.600,-.250,.140),
 (15,'盒子','粉色','方形',.330,.560,.240),(16,'盒子','蓝色','方形',.330,-.560,.240),(17,'碗','白色','圆柱',.800,.000,.200),
 (18,'纽扣','粉色','圆柱',.800,.020,.030),(19,'蜡笔','绿色','圆柱',.790,-.030,.090)]),
'zh_mianbao':('面包店柜台: 前排甜甜圈 粉/棕/粉/白; 第二排面包 棕大/棕小/白小; 第三排蛋挞 黄/黄, 棕羊角包, 绿蛋糕. 两个银托盘 左前(12) 右前(13); 棕篮子(左后, 里面有一个棕色小面包 15); 粉盒子(右后, 空).',[
 (1,'甜甜圈','粉色','圆柱',.300,.240,.090),(2,'甜甜圈','棕色','圆柱',.300,.120,.090),(3,'甜甜圈','粉色','圆柱',.300,.000,.090),(4,'甜甜圈','白色','圆柱',.300,-.120,.090),
 (5,'面包','棕色','方形',.460,.220,.220),(6,'面包','棕色','方形',.460,.020,.140),(7,'面包','白色','方形',.460,-.160,.140),
 (8,'蛋挞','黄色','圆柱',.620,.200,.080),(9,'蛋挞','黄色','圆柱',.620,.080,.080),(10,'羊角包','棕色','方形',.620,-.060,.150),(11,'蛋糕','绿色','圆柱',.620,-.240,.160),
 (12,'托盘','银色','方形',.330,.580,.300),(13,'托盘','银色','方形',.330,-.580,.300),(14,'篮子','棕色','方形',.800,.320,.280),
 (15,'面包','棕色','方形',.800,.330,.140),(16,'盒子','粉色','方形',.800,-.300,.220)]),
}
def main():
    d=os.path.join(os.path.dirname(__file__),'..','scenes')
    for k,(c,objs) in S.items():
        L=['<?xml version="1.0" encoding="utf-8"?>','<!-- blind set 11: %s -->'%c,'<semantic_map frame="robot">']
        for i,n,col,sh,x,y,s in objs:
            z=0.650 if n in CONT else T+s/2
            L.append('  <object id="%d" name="%s" color="%s" shape="%s" x="%.3f" y="%.3f" z="%.4f" size="%.3f"/>'%(i,n,col,sh,x,y,z,s))
        L.append('</semantic_map>')
        open(os.path.join(d,k+'.xml'),'w',encoding='utf-8').write('\n'.join(L)+'\n')
if __name__=='__main__': main()
