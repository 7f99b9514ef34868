"""Chinese episodes, typed by hand on their own (not translated from en.py). Register: brisk Kunming /
Yunnan Mandarin — 整 (do/get), 克 (= 去), 盒子头/桶头 (= 里头), 一哈 (= 一下), 哪点 (= 哪里), 哪样 (= 什么),
没得 (= 没有), 莫 (= 别), 左手边/右手边, 前头/后头, 嘛/咯/喃; digits for numbers."""
from common import A, D, L, O, Q, cnt, ep, objs, sort, EPISODES

SS, WJ = "zh_shousitai", "zh_wanjudian"
PB, CT, TR = "parts_bench", "craft_table", "toy_restock"

# ---------------------------------------------------------------- zh_shousitai
# 寿司 1 橙 2 红 3 白 4 红 5 红 (前头一排, 左->右); 20 红 in 桶 18
# 三文鱼 6 大 7 小 (橙; 21 小 in 桶 18); 金枪鱼 8 红; 玉子烧 9 黄
# 手卷 10 大 11 小 (绿); 芥末 12 绿; 饭勺 13 白; 最后一排 姜片 14, 15 粉
# 托盘 16 左前 17 右前 (黑); 桶 18 棕 后左; 碗 19 绿 后右
ep(SS, 1, "plain", "玉子烧整克绿碗头。", {}, sort(1, [9], 19))
ep(SS, 1, "quantity", "红寿司拿3个，放左手边托盘。", {}, sort(3, [2, 4, 5], 16))
ep(SS, 1, "quantity:all-but", "寿司留2个，其他全部放右手边托盘头。", Q("3个。"), sort(3, [1, 2, 3, 4, 5], 17))
ep(SS, 1, "location:middle inside", "中间那个寿司，放克桶头。", {}, sort(1, [3], 18),
   [("from", "寿司", {}, "mid")])
ep(SS, 1, "location:middle", "红寿司中间那个，整克绿碗。", {}, sort(1, [4], 19),
   [("from", "寿司", {"color": "红色"}, "mid")])
ep(SS, 1, "size", "大的三文鱼，右手边托盘。", {}, sort(1, [6], 17))
ep(SS, 1, "quantity:both inside", "两个姜片都拿克桶头。", {}, sort(2, [14, 15], 18))
ep(SS, 1, "location:superlative", "离你最近那个寿司，放左边托盘。", {}, sort(1, [3], 16),
   [("from", "寿司", {}, "near")])
ep(SS, 1, "conjunction", "金枪鱼跟芥末，一起放克绿碗。", {}, sort(2, [8, 12], 19))
ep(SS, 1, "correction size", "小手卷放左手边托盘——不对，右手边。", {}, sort(1, [11], 17))
ep(SS, 1, "location:ordinal inside", "从右数第二个寿司，整克桶头。", {}, sort(1, [4], 18),
   [("from", "寿司", {}, ("r", 2))])
ep(SS, 1, "exclusion location:row", "第三排除了饭勺，其他都放右边托盘。", Q("3个都要。"), sort(3, [10, 11, 12], 17))
ep(SS, 1, "conjunction", "饭勺放克绿碗，玉子烧也放克。", {}, sort(2, [9, 13], 19))
ep(SS, 1, "plain", "白色那个寿司，左边托盘。", {}, sort(1, [3], 16))
ep(SS, 1, "correction conjunction size", "大三文鱼跟大手卷，放克左手边托盘——右手边的。", {}, sort(2, [6, 10], 17))
ep(SS, 1, "exclusion inside", "莫拿红的，其他寿司都整克桶头。", Q("2个。"), sort(2, [1, 3], 18))
ep(SS, 1, "location:superlative", "左手边那个手卷，放右边托盘。", {}, sort(1, [10], 17),
   [("from", "手卷", {}, "left")])
ep(SS, 1, "question:count inside", "桌子上头有几个寿司？", L("桌子上头。"), cnt(5))
ep(SS, 1, "question:what inside", "桶头有哪样？", {}, objs([20, 21]))
ep(SS, 1, "question:where inside", "三文鱼都在哪点？", {}, objs([6, 7, 21]))

ep(SS, 2, "quantity inside", "红寿司拿4个，放克绿碗。", Q("那就3个嘛。"), sort(3, [2, 4, 5], 19))
ep(SS, 2, "echo-replace", "黄寿司放左手边托盘。", O("没得黄的？那就白的嘛。"), sort(1, [3], 16))
ep(SS, 2, "echo-replace inside", "金枪鱼整克盒子头。", D("没得盒子？放桶头。"), sort(1, [8], 18))
ep(SS, 2, "choice location:superlative", "那个红寿司放右边托盘。", O("最左边那个。"), sort(1, [2], 17),
   [("from", "寿司", {"color": "红色"}, "left")])
ep(SS, 2, "choice size fragment:des", "那个手卷放黑托盘。", A(O("小的。"), D("右手边那个。")), sort(1, [11], 17),
   [("to", "托盘", {}, "right")])
ep(SS, 2, "echo-replace size", "绿的三文鱼放桶头。", O("橙的，大的那个。"), sort(1, [6], 18))
ep(SS, 2, "quantity", "姜片整3个克绿碗头。", Q("那就2个。"), sort(2, [14, 15], 19))
ep(SS, 2, "fragment:des", "玉子烧放克蓝碗。", D("哦，绿碗。"), sort(1, [9], 19))
ep(SS, 2, "correction fragment:des", "芥末放左手边碗头。", D("不对，右手边。"), sort(1, [12], 19))
ep(SS, 2, "location:middle", "中间那个姜片，放右手边托盘。", O("左边那个。"), sort(1, [14], 17),
   [("from", "姜片", {}, "nomid"), ("from", "姜片", {}, "left")])
ep(SS, 2, "choice size fragment:des", "大手卷放克黑托盘头。", D("左手边的。"), sort(1, [10], 16),
   [("to", "托盘", {}, "left")])
ep(SS, 2, "quantity", "白寿司拿2个，放左边托盘。", Q("1个就得了。"), sort(1, [3], 16))
ep(SS, 2, "exclusion quantity", "寿司除了橙的，全部5个整克桶头。", Q("那就4个。"), sort(4, [2, 3, 4, 5], 18))
ep(SS, 2, "echo-replace", "芥末放右边篮子头。", D("篮子没得？那放右手边托盘。"), sort(1, [12], 17))
ep(SS, 2, "question:count", "桌子上头有几个黄手卷？", O("黄的。"), cnt(0))
ep(SS, 2, "question:where echo-replace", "白金枪鱼在哪点？", O("红的嘛。"), objs([8]))
ep(SS, 2, "quantity inside size", "小三文鱼2个，放左手边托盘。", Q("桌子上那1个就行。"), sort(1, [7], 16))

ep(SS, 3, "quantity", "整点红寿司。", A(Q("3个。"), D("右手边托盘。")), sort(3, [2, 4, 5], 17))
ep(SS, 3, "fragment:obj", "芥末。", A(Q("1个。"), D("绿碗头。")), sort(1, [12], 19))
ep(SS, 3, "quantity:both inside", "姜片放克桶头。", Q("两个都要。"), sort(2, [14, 15], 18))
ep(SS, 3, "fragment:obj quantity", "粉色的。", A(O("姜片嘛。"), Q("2个。"), D("左边托盘。")), sort(2, [14, 15], 16))
ep(SS, 3, "size", "小手卷拿一哈。", A(Q("1个。"), D("右手边托盘。")), sort(1, [11], 17))
ep(SS, 3, "fragment:obj inside", "黄色那个。", A(O("玉子烧。"), D("桶头。")), sort(1, [9], 18))
ep(SS, 3, "location:superlative", "三文鱼，右边那个。", A(Q("1个。"), D("绿碗。")), sort(1, [7], 19),
   [("from", "三文鱼", {}, "right")])
ep(SS, 3, "quantity", "寿司整几个克左手边托盘。", Q("4个。"), sort(4, [1, 2, 3, 4, 5], 16))
ep(SS, 3, "location:row location:superlative fragment:obj", "第二排最右边那个。",
   A(O("玉子烧。"), Q("1个。"), D("右边托盘。")), sort(1, [9], 17),
   [("from", None, {"x": 0.450}, "right")])
ep(SS, 3, "plain", "饭勺嘛，收一哈。", A(Q("1个。"), D("绿碗头。")), sort(1, [13], 19))
ep(SS, 3, "question:count fragment:obj inside", "有几个喃？", A(O("桌子上的手卷。"), L("桌子上头。")), cnt(2))
ep(SS, 3, "question:where fragment:obj", "黄的在哪点？", O("玉子烧。"), objs([9]))
ep(SS, 3, "exclusion location:row inside", "前头一排，白的莫要，其他的收一哈。", A(Q("4个都要。"), D("桶头。")),
   sort(4, [1, 2, 4, 5], 18))

ep(SS, 4, "quantity inside", "三文鱼整3个。", A(Q("那就2个。"), D("左边托盘。")), sort(2, [6, 7], 16))
ep(SS, 4, "echo-replace inside", "蓝寿司。", A(O("没得蓝的？橙的嘛。"), Q("1个。"), D("桶头。")), sort(1, [1], 18))
ep(SS, 4, "choice location:ordinal", "那个寿司。", A(O("从左数第三个。"), D("绿碗头。")), sort(1, [3], 19),
   [("from", "寿司", {}, ("l", 3))])
ep(SS, 4, "quantity:both echo-replace inside", "手卷放篮子头。", A(Q("两个都要。"), D("没得篮子，放桶头。")),
   sort(2, [10, 11], 18))
ep(SS, 4, "echo-replace", "红玉子烧。", A(O("黄的嘛。"), Q("1个。"), D("右手边托盘。")), sort(1, [9], 17))
ep(SS, 4, "quantity", "姜片拿3个。", A(Q("2个就得了。"), D("绿碗。")), sort(2, [14, 15], 19))
ep(SS, 4, "location:middle size", "中间那个手卷。", A(O("大的。"), D("右边托盘。")), sort(1, [10], 17),
   [("from", "手卷", {}, "nomid")])
ep(SS, 4, "choice correction location:superlative", "那个姜片。", A(O("左边——不对，右边那个。"), D("左边托盘。")),
   sort(1, [15], 16), [("from", "姜片", {}, "right")])
ep(SS, 4, "choice", "那个绿的。", A(O("芥末。"), D("左手边托盘。")), sort(1, [12], 16))
ep(SS, 4, "quantity choice fragment:des", "红寿司放黑托盘。", A(Q("2个。"), D("右手边的。")), sort(2, [2, 4, 5], 17))
ep(SS, 4, "quantity:both inside size", "小三文鱼，两个都要。", A(Q("那就1个。"), D("绿碗头。")), sort(1, [7], 19))
ep(SS, 4, "echo-replace size inside", "白手卷。", A(O("绿的，小的那个。"), D("桶头。")), sort(1, [11], 18))

# ---------------------------------------------------------------- zh_wanjudian
# 悠悠球 1 蓝 2 红 3 蓝 4 黄 (前头一排, even); 18 红 in 篮子 16; 19 蓝 in 盒子 13
# 恐龙 5 大绿 6 小绿 7 小红 (17 小绿 in 篮子 16); 水枪 8 蓝
# 拼图 9 大黄 10 小黄; 风车 11 红 12 黄
# 盒子 13 前右 14 后右 (红, same y); 桶 15 黄 前左; 篮子 16 绿 后左
ep(WJ, 1, "plain", "水枪整克黄桶头。", {}, sort(1, [8], 15))
ep(WJ, 1, "quantity inside", "蓝悠悠球2个，放前头那个红盒子。", {}, sort(2, [1, 3], 13),
   [("to", "盒子", {}, "front")])
ep(WJ, 1, "quantity:all-but inside", "悠悠球留1个，其他全部放篮子头。", Q("3个。"), sort(3, [1, 2, 3, 4], 16))
ep(WJ, 1, "size", "大恐龙放后头那个盒子。", {}, sort(1, [5], 14), [("to", "盒子", {}, "back")])
ep(WJ, 1, "quantity:both", "两个拼图都整克桶头。", {}, sort(2, [9, 10], 15))
ep(WJ, 1, "size inside", "小恐龙，红的那个，放篮子。", {}, sort(1, [7], 16))
ep(WJ, 1, "location:ordinal", "从左数第二个悠悠球，放后头盒子。", {}, sort(1, [2], 14),
   [("from", "悠悠球", {}, ("l", 2))])
ep(WJ, 1, "correction location:superlative", "右手边那个风车，放前头盒子——不对，后头那个。", {}, sort(1, [12], 14),
   [("from", "风车", {}, "right")])
ep(WJ, 1, "conjunction size", "小拼图跟红风车，一起放黄桶。", {}, sort(2, [10, 11], 15))
ep(WJ, 1, "location:row quantity:all", "第三排的风车，全部整克篮子头。", Q("全部。"), sort(2, [11, 12], 16))
ep(WJ, 1, "exclusion size inside", "除了大的，恐龙全部放前头盒子。", Q("2个。"), sort(2, [6, 7], 13))
ep(WJ, 1, "location:superlative", "左手边那个蓝悠悠球，整克桶头。", {}, sort(1, [1], 15),
   [("from", "悠悠球", {"color": "蓝色"}, "left")])
ep(WJ, 1, "conjunction", "黄悠悠球放篮子头，蓝水枪也放克。", {}, sort(2, [4, 8], 16))
ep(WJ, 1, "location:superlative", "离你最近那个拼图，放后头盒子。", {}, sort(1, [10], 14),
   [("from", "拼图", {}, "near")])
ep(WJ, 1, "location:superlative inside", "最右边那个悠悠球，放前头盒子。", {}, sort(1, [4], 13),
   [("from", "悠悠球", {}, "right")])
ep(WJ, 1, "question:what inside", "篮子头有哪样？", {}, objs([17, 18]))
ep(WJ, 1, "question:count inside", "桌子上头有几个悠悠球？", L("桌子上头。"), cnt(4))
ep(WJ, 1, "question:where inside", "蓝悠悠球都在哪点？", {}, objs([1, 3, 19]))

ep(WJ, 2, "quantity inside", "红悠悠球整2个克篮子头。", Q("那就1个嘛。"), sort(1, [2], 16))
ep(WJ, 2, "echo-replace", "紫色的恐龙放黄桶。", O("没得紫的？红的嘛。"), sort(1, [7], 15))
ep(WJ, 2, "echo-replace", "水枪放托盘头。", D("没得托盘？放篮子头。"), sort(1, [8], 16))
ep(WJ, 2, "choice location:superlative", "那个蓝悠悠球，放克后头盒子。", O("右手边那个。"), sort(1, [3], 14),
   [("from", "悠悠球", {"color": "蓝色"}, "right")])
ep(WJ, 2, "choice size fragment:des inside", "大拼图放红盒子。", D("前头那个。"), sort(1, [9], 13),
   [("to", "盒子", {}, "front")])
ep(WJ, 2, "choice fragment:des", "那个风车放红盒子头。", A(O("黄的。"), D("后头的。")), sort(1, [12], 14))
ep(WJ, 2, "size echo-replace", "大红恐龙放篮子。", O("小的嘛，红的那个。"), sort(1, [7], 16))
ep(WJ, 2, "quantity", "拼图整3个克黄桶。", Q("2个就得了。"), sort(2, [9, 10], 15))
ep(WJ, 2, "correction fragment:des size", "拼图小的那个，放左手边盒子。", D("不对——后头那个。"), sort(1, [10], 14),
   [("to", "盒子", {}, "back")])
ep(WJ, 2, "location:middle location:ordinal", "中间那个悠悠球，放黄桶。", O("从右数第二个。"), sort(1, [3], 15),
   [("from", "悠悠球", {}, "nomid"), ("from", "悠悠球", {}, ("r", 2))])
ep(WJ, 2, "echo-replace inside", "绿风车放前头盒子。", O("那就红的。"), sort(1, [11], 13))
ep(WJ, 2, "fragment:des size quantity:both", "小恐龙两个都放蓝桶。", D("哦，黄桶。"), sort(2, [6, 7], 15))
ep(WJ, 2, "exclusion quantity", "除了黄的，悠悠球全部4个整克后头盒子。", Q("那就3个。"), sort(3, [1, 2, 3], 14))
ep(WJ, 2, "question:count", "桌子上头有几个白恐龙？", O("白的。"), cnt(0))
ep(WJ, 2, "question:where echo-replace", "黑水枪在哪点？", O("蓝的嘛。"), objs([8]))
ep(WJ, 2, "echo-replace size", "大恐龙放碗头。", D("没得碗？那就放黄桶头。"), sort(1, [5], 15))

ep(WJ, 3, "quantity:both", "蓝悠悠球整克黄桶。", Q("两个都要。"), sort(2, [1, 3], 15))
ep(WJ, 3, "fragment:obj", "水枪。", A(Q("1个。"), D("后头那个盒子。")), sort(1, [8], 14))
ep(WJ, 3, "quantity:both", "风车。", A(Q("两个都整。"), D("篮子头。")), sort(2, [11, 12], 16))
ep(WJ, 3, "quantity inside", "黄的拼图。", A(Q("两个。"), D("前头盒子。")), sort(2, [9, 10], 13))
ep(WJ, 3, "size quantity inside", "小恐龙收一哈。", A(Q("2个都收。"), D("篮子头。")), sort(2, [6, 7], 16))
ep(WJ, 3, "location:superlative", "左手边那个拼图。", A(Q("1个。"), D("黄桶。")), sort(1, [9], 15),
   [("from", "拼图", {}, "left")])
ep(WJ, 3, "location:row fragment:obj", "那个红的，第三排的。", A(O("风车。"), D("黄桶头。")), sort(1, [11], 15))
ep(WJ, 3, "quantity:all-but", "恐龙留1个，其他的收一哈。", A(Q("2个。"), D("后头盒子。")), sort(2, [5, 6, 7], 14))
ep(WJ, 3, "location:row location:superlative fragment:obj inside", "第二排最左边那个。",
   A(O("大恐龙。"), Q("1个。"), D("前头盒子。")), sort(1, [5], 13), [("from", None, {"x": 0.460}, "left")])
ep(WJ, 3, "question:count fragment:obj", "数一哈，有几个？", A(O("桌子上的拼图。"), L("桌子上头。")), cnt(2))
ep(WJ, 3, "question:where fragment:obj inside", "绿的都在哪点？", O("恐龙。"), objs([5, 6, 17]))
ep(WJ, 3, "correction quantity", "风车整1个。", D("前头盒子——不对，篮子头。"), sort(1, [11, 12], 16))
ep(WJ, 3, "plain", "黄悠悠球。", A(Q("1个。"), D("后头盒子。")), sort(1, [4], 14))

ep(WJ, 4, "quantity", "拼图整3个。", A(Q("2个嘛。"), D("篮子头。")), sort(2, [9, 10], 16))
ep(WJ, 4, "choice", "那个悠悠球。", A(O("红的。"), D("黄桶头。")), sort(1, [2], 15))
ep(WJ, 4, "echo-replace", "白水枪。", A(O("蓝的嘛。"), Q("1个。"), D("前头盒子。")), sort(1, [8], 13))
ep(WJ, 4, "quantity size choice fragment:des", "恐龙放红盒子。", A(Q("两个小的。"), O("小的两个。"), D("后头那个。")),
   sort(2, [6, 7], 14))
ep(WJ, 4, "echo-replace size", "绿拼图。", A(O("黄的，小的那个。"), D("黄桶。")), sort(1, [10], 15))
ep(WJ, 4, "quantity", "红恐龙，两个。", A(Q("1个就得了。"), D("篮子头。")), sort(1, [7], 16))
ep(WJ, 4, "location:middle", "中间那个风车。", A(O("左手边的。"), D("后头盒子。")), sort(1, [11], 14),
   [("from", "风车", {}, "nomid"), ("from", "风车", {}, "left")])
ep(WJ, 4, "choice fragment:obj", "蓝的。", A(O("水枪。"), Q("1个。"), D("篮子头。")), sort(1, [8], 16))
ep(WJ, 4, "exclusion echo-replace", "悠悠球放碗头。", A(Q("除了黄的，都要。"), D("没得碗，放后头盒子。")),
   sort(3, [1, 2, 3], 14))
ep(WJ, 4, "quantity inside size", "小绿恐龙2个。", A(Q("桌子上那1个。"), D("前头盒子。")), sort(1, [6], 13))

# ---------------------------------------------------------------- English-valued maps, Chinese words
# parts_bench: 垫片 gasket, 轴承 bearing, 卡钳 caliper, 活塞 piston, 皮带轮 pulley, 机油尺 dipstick,
#   软管 hose, 皮带 belt; 托盘 (two grey), 红盒子, (bin never named in Chinese)
ep(PB, 1, "en-values inside", "卡钳整克红盒子头。", {}, sort(1, [9], 19))
ep(PB, 1, "en-values quantity", "黑垫片拿2个，放左手边托盘。", {}, sort(2, [1, 2, 4], 17))
ep(PB, 1, "en-values location:middle", "中间那个垫片，放右边托盘。", {}, sort(1, [3], 18),
   [("from", "gasket", {}, "mid")])
ep(PB, 1, "en-values quantity:both inside", "两个活塞都放克红盒子。", {}, sort(2, [10, 11], 19))
ep(PB, 1, "en-values question:count inside", "桌子上头有几个活塞？", L("桌子上头。"), cnt(2))
ep(PB, 2, "en-values quantity", "红垫片整3个克左边托盘。", Q("那就2个。"), sort(2, [3, 5], 17))
ep(PB, 2, "en-values echo-replace", "蓝软管放右手边托盘。", O("没得蓝的？黑的嘛。"), sort(1, [14], 18))
ep(PB, 2, "en-values choice size fragment:des", "大轴承放灰托盘。", D("左手边那个。"), sort(1, [6], 17),
   [("to", "tray", {}, "left")])
ep(PB, 2, "en-values echo-replace inside", "皮带放篮子头。", D("没得篮子？放红盒子。"), sort(1, [16], 19))
ep(PB, 3, "en-values plain", "机油尺收一哈。", A(Q("1个。"), D("左边托盘。")), sort(1, [13], 17))
ep(PB, 3, "en-values fragment:obj inside", "红软管。", A(Q("1根。"), D("红盒子头。")), sort(1, [15], 19))
ep(PB, 3, "en-values size quantity:both", "小轴承放右手边托盘。", Q("两个都要。"), sort(2, [7, 8], 18))
ep(PB, 4, "en-values quantity", "活塞整3个。", A(Q("2个就得了。"), D("右边托盘。")), sort(2, [10, 11], 18))
ep(PB, 4, "en-values choice location:superlative inside", "那个黑垫片。", A(O("最右边那个。"), D("红盒子头。")),
   sort(1, [4], 19), [("from", "gasket", {"color": "black"}, "right")])
ep(PB, 4, "en-values echo-replace", "绿皮带轮。", A(O("黑的嘛。"), D("左手边托盘。")), sort(1, [12], 17))

# craft_table: 毛线球 yarn, 毛毡 felt, 蕾丝 lace, 锥子 awl, 牛角扣 toggle; 篮子 (two brown), 粉盒子, 绿碗
ep(CT, 1, "en-values", "锥子放克粉盒子头。", {}, sort(1, [8], 14))
ep(CT, 1, "en-values quantity inside", "蓝牛角扣3个，整克左边篮子。", {}, sort(3, [1, 3, 4], 12))
ep(CT, 1, "en-values size", "大毛线球放右手边篮子。", {}, sort(1, [5], 13))
ep(CT, 1, "en-values quantity:both inside", "两块毛毡都放绿碗头。", {}, sort(2, [9, 10], 15))
ep(CT, 2, "en-values quantity inside", "棕牛角扣拿2个，放粉盒子。", Q("那就1个。"), sort(1, [2], 14))
ep(CT, 2, "en-values echo-replace", "蓝毛线球放右边篮子。", O("没得蓝的？绿的嘛。"), sort(1, [7], 13))
ep(CT, 2, "en-values choice fragment:des", "蕾丝放棕篮子。", D("右手边那个。"), sort(1, [11], 13),
   [("to", "basket", {}, "right")])
ep(CT, 2, "en-values location:middle location:ordinal", "中间那个牛角扣，放绿碗。", O("从左数第二个。"),
   sort(1, [2], 15), [("from", "toggle", {}, "nomid"), ("from", "toggle", {}, ("l", 2))])
ep(CT, 3, "en-values quantity:both", "红毛线球。", A(Q("两个都要。"), D("粉盒子头。")), sort(2, [5, 6], 14))
ep(CT, 3, "en-values fragment:obj inside", "粉色的那块。", A(O("毛毡。"), D("左边篮子。")), sort(1, [10], 12))
ep(CT, 3, "en-values plain", "锥子。", A(Q("1个。"), D("左手边篮子。")), sort(1, [8], 12))
ep(CT, 4, "en-values quantity", "毛毡整3块。", A(Q("2块就得了。"), D("右边篮子。")), sort(2, [9, 10], 13))
ep(CT, 4, "en-values choice", "那个毛线球。", A(O("绿的。"), D("粉盒子。")), sort(1, [7], 14))
ep(CT, 4, "en-values echo-replace inside", "白毛毡。", A(O("粉的嘛。"), D("绿碗头。")), sort(1, [10], 15))

# toy_restock: 卡祖笛 kazoo, 彩虹圈 slinky, 回旋镖 boomerang, 万花筒 kaleidoscope, 口琴 harmonica;
#   橙色托盘, 白盒子 (bins never named in Chinese)
ep(TR, 1, "en-values inside", "回旋镖整克白盒子头。", {}, sort(1, [9], 17))
ep(TR, 1, "en-values quantity", "红卡祖笛3个，放橙色托盘。", {}, sort(3, [1, 2, 5], 16))
ep(TR, 1, "en-values location:middle inside", "中间那个卡祖笛，放白盒子。", {}, sort(1, [3], 17),
   [("from", "kazoo", {}, "mid")])
ep(TR, 1, "en-values quantity:both", "两个口琴都放克托盘头。", {}, sort(2, [12, 13], 16))
ep(TR, 2, "en-values quantity inside", "红卡祖笛整4个，放白盒子。", Q("那就3个嘛。"), sort(3, [1, 2, 5], 17))
ep(TR, 2, "en-values echo-replace", "绿万花筒放托盘头。", O("没得绿的？黄的嘛。"), sort(1, [11], 16))
ep(TR, 2, "en-values choice inside", "那个口琴放白盒子。", O("银的。"), sort(1, [12], 17))
ep(TR, 2, "en-values echo-replace size", "大彩虹圈放篮子头。", D("没得篮子，放托盘。"), sort(1, [6], 16))
ep(TR, 3, "en-values quantity:both inside", "万花筒。", A(Q("两个都要。"), D("白盒子头。")), sort(2, [10, 11], 17))
ep(TR, 3, "en-values size quantity", "小彩虹圈放托盘头。", Q("2个。"), sort(2, [7, 8], 16))
ep(TR, 3, "en-values location:ordinal", "从右数第二个卡祖笛。", A(Q("1个。"), D("白盒子。")), sort(1, [4], 17),
   [("from", "kazoo", {}, ("r", 2))])
ep(TR, 4, "en-values quantity", "口琴整3个。", A(Q("2个嘛。"), D("橙色托盘。")), sort(2, [12, 13], 16))
ep(TR, 4, "en-values choice", "那个卡祖笛。", A(O("黄的。"), D("托盘头。")), sort(1, [3], 16))
ep(TR, 4, "en-values echo-replace inside", "蓝回旋镖。", A(O("橙色的嘛。"), D("白盒子头。")), sort(1, [9], 17))
