# writes the five maps; objects at z = 0.625 + size/2, containers at z = 0.650
CONT = {"basket","box","bin","bucket","tray","bowl","篮子","盒子","桶","托盘","碗","垃圾桶"}
SHAPE = {"carabiner":"torus","lantern":"cylinder","mug":"cylinder","compass":"cylinder","whistle":"cylinder",
 "rope":"torus","mackerel":"box","clam":"sphere","crab":"box","squid":"cylinder","lobster":"box","oyster":"sphere",
 "eel":"cylinder","octopus":"sphere","salmon":"box","collar":"torus","leash":"box","bone":"box","brush":"box",
 "mouse":"sphere","scoop":"box","frisbee":"cylinder","拨片":"box","口琴":"box","笛子":"cylinder","铃鼓":"cylinder",
 "沙锤":"sphere","火花塞":"cylinder","螺母":"cylinder","手电筒":"cylinder","抹布":"box","保险丝":"box","车钥匙":"box"}
S = {}
S["camping"] = ("Camping table: front row of 5 carabiners (orange, blue, orange, purple, blue); row 2 green lanterns big/small, blue mug, grey mug; row 3 compass, whistle, rope. TWO GREY BUCKETS, left (13) and right (14); green box at the back holds a blue carabiner (16) and a yellow whistle (17).", [
 (1,"carabiner","orange",.280,.240,.080),(2,"carabiner","blue",.280,.120,.080),(3,"carabiner","orange",.280,.000,.080),
 (4,"carabiner","purple",.280,-.120,.080),(5,"carabiner","blue",.280,-.240,.080),
 (6,"lantern","green",.440,.230,.160),(7,"lantern","green",.440,.080,.100),(8,"mug","blue",.440,-.070,.100),(9,"mug","grey",.440,-.220,.100),
 (10,"compass","silver",.600,.150,.070),(11,"whistle","yellow",.600,.000,.060),(12,"rope","red",.600,-.160,.200),
 (13,"bucket","grey",.350,.560,.240),(14,"bucket","grey",.350,-.560,.240),(15,"box","green",.800,.020,.280),
 (16,"carabiner","blue",.790,.050,.080),(17,"whistle","yellow",.820,-.020,.060)])
S["fish_market"] = ("Fish market, crowded (16 loose): front row 4 mackerels (silver, silver, blue, silver) + 2 white clams; row 2 red crabs big/small, brown crab small, 2 pink squids; row 3 red lobster, grey oyster, black eel, purple octopus, pink salmon. White box (left) and WHITE bucket (right); blue tray at the back holds a silver mackerel (20) and a small red crab (21).", [
 (1,"mackerel","silver",.260,.300,.220),(2,"mackerel","silver",.260,.180,.220),(3,"mackerel","blue",.260,.060,.220),
 (4,"mackerel","silver",.260,-.060,.220),(5,"clam","white",.260,-.180,.060),(6,"clam","white",.260,-.300,.060),
 (7,"crab","red",.420,.280,.160),(8,"crab","red",.420,.140,.100),(9,"crab","brown",.420,.000,.100),
 (10,"squid","pink",.420,-.140,.180),(11,"squid","pink",.420,-.280,.180),
 (12,"lobster","red",.580,.240,.260),(13,"oyster","grey",.580,.100,.080),(14,"eel","black",.580,-.040,.300),
 (15,"octopus","purple",.580,-.180,.200),(16,"salmon","pink",.580,-.320,.300),
 (17,"box","white",.350,.620,.260),(18,"bucket","white",.350,-.620,.240),(19,"tray","blue",.820,.040,.300),
 (20,"mackerel","silver",.800,.080,.220),(21,"crab","red",.850,-.010,.100)])
S["pet_shelf"] = ("Pet-care shelf: front row collars red/black/red/purple + black leash; row 2 white bones big/small, brown bone small, blue brush; row 3 grey toy mouse, yellow scoop, orange frisbee. PURPLE basket (left) and PURPLE box (right); grey bin at the back holds a red collar (16) and a grey mouse (17).", [
 (1,"collar","red",.300,.240,.120),(2,"collar","black",.300,.120,.120),(3,"collar","red",.300,.000,.120),
 (4,"collar","purple",.300,-.120,.120),(5,"leash","black",.300,-.250,.250),
 (6,"bone","white",.460,.210,.160),(7,"bone","white",.460,.060,.100),(8,"bone","brown",.460,-.090,.100),(9,"brush","blue",.460,-.240,.150),
 (10,"mouse","grey",.620,.160,.070),(11,"scoop","yellow",.620,.000,.150),(12,"frisbee","orange",.620,-.170,.230),
 (13,"basket","purple",.380,.580,.280),(14,"box","purple",.360,-.580,.260),(15,"bin","grey",.820,.100,.260),
 (16,"collar","red",.810,.120,.120),(17,"mouse","grey",.840,.060,.070)])
S["zh_yueqi"] = ("乐器室 (zh values): front row 5 拨片 红/黄/红/黑/红; row 2 口琴 银大/银小/蓝小 + 绿笛子; row 3 红铃鼓, 黄沙锤 x2. 黑盒子 (left) holds a 红拨片 (16) and a 黄沙锤 (17); TWO 篮子 on the right: 红 (front, 14) and 蓝 (back, 15).", [
 (1,"拨片","红",.300,.240,.040),(2,"拨片","黄",.300,.120,.040),(3,"拨片","红",.300,.000,.040),
 (4,"拨片","黑",.300,-.120,.040),(5,"拨片","红",.300,-.240,.040),
 (6,"口琴","银",.450,.220,.150),(7,"口琴","银",.450,.080,.100),(8,"口琴","蓝",.450,-.060,.100),(9,"笛子","绿",.450,-.220,.300),
 (10,"铃鼓","红",.620,.160,.200),(11,"沙锤","黄",.620,.000,.150),(12,"沙锤","黄",.620,-.150,.150),
 (13,"盒子","黑",.370,.595,.260),(14,"篮子","红",.330,-.570,.280),(15,"篮子","蓝",.780,-.480,.280),
 (16,"拨片","红",.360,.615,.040),(17,"沙锤","黄",.390,.575,.150)])
S["zh_chexiu"] = ("修车铺 (zh values): front row 4 火花塞 银/银/金/银; row 2 螺母 银大/银小/金小 + 黑手电筒; row 3 灰抹布, 保险丝 红/蓝, 黑车钥匙. TWO ORANGE containers: 橙桶 (left, 13) and 橙盒子 (right, 14); 灰托盘 at the back holds a 红保险丝 (16) and a 银火花塞 (17).", [
 (1,"火花塞","银",.280,.200,.080),(2,"火花塞","银",.280,.070,.080),(3,"火花塞","金",.280,-.060,.080),(4,"火花塞","银",.280,-.190,.080),
 (5,"螺母","银",.440,.220,.080),(6,"螺母","银",.440,.090,.050),(7,"螺母","金",.440,-.040,.050),(8,"手电筒","黑",.440,-.200,.180),
 (9,"抹布","灰",.600,.180,.200),(10,"保险丝","红",.600,.030,.040),(11,"保险丝","蓝",.600,-.100,.040),(12,"车钥匙","黑",.600,-.240,.080),
 (13,"桶","橙",.360,.580,.240),(14,"盒子","橙",.360,-.580,.260),(15,"托盘","灰",.810,.010,.300),
 (16,"保险丝","红",.800,.040,.040),(17,"火花塞","银",.830,-.040,.080)])
if __name__ == "__main__":
    for k,(desc,objs) in S.items():
        L = ['<?xml version="1.0" encoding="utf-8"?>', f'<!-- blind set 12: {desc} -->', '<semantic_map frame="robot">']
        for i,n,c,x,y,s in objs:
            z = .650 if n in CONT else .625 + s/2
            L.append(f'  <object id="{i}" name="{n}" color="{c}" shape="{SHAPE.get(n,"box")}" x="{x:.3f}" y="{y:.3f}" z="{z:.4f}" size="{s:.3f}"/>')
        L.append('</semantic_map>')
        open(f"scenes/{k}.xml","w",encoding="utf-8").write("\n".join(L)+"\n")
