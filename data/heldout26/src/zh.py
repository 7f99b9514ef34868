"""Chinese episodes of blind set 26, typed by hand and written on their own (not translated).
Register: formal written Mandarin with exact measure words (只、颗、张、把、片、台、条、座), plus
north-eastern colloquial speakers (整、咋、嘎哈、俩、仨、那旮沓、老多了、麻溜儿)."""
from common import E, S, N, W, O, D, Q

C = "zh_chaxi"   # 17 黑托盘 左前, 18 黑托盘 右后, 19 白碗 右前, 20 黄盒子 左后
J = "zh_qiju"    # 17 红盒子 左前, 18 红盒子 左后, 19 白碗 右前, 20 棕篮子 右后
B = "bike_bench"       # en values: 18 bin 左前, 19 bin 右前, 20 bin 左后, 21 黑 box 右后
A = "aquarium_shelf"   # en values: 17 bucket 右前, 18 bucket 右后, 19 白 tray 左前, 20 绿 box 左后
G = "game_table"       # en values: 19 棕 box 左前, 20 棕 box 右前, 21 白 bowl 左后, 22 黑 tray 右后

# ---------------------------------------------------------------- zh_chaxi 茶席
# d1
E(1, C, "location:ordinal location:row", "请将第一排从左数第二只白色品茗杯移至左前方的托盘内。",
  S(1, [2], 17), chk="s.L(2, s.g(name='品茗杯', color='白色'))", tchk="s.L(1, s.cg('托盘'))")
E(1, C, "size location:compound", "将那只大号白色公道杯放入右后方的黑色托盘。", S(1, [6], 18),
  tchk="s.R(1, s.cg('托盘'))")
E(1, C, "quantity:both inside", "把两只绿色品茗杯都放到左边的托盘里。", S(2, [3, 5], 17),
  chk="s.g(name='品茗杯', color='绿色')")
E(1, C, "location:middle location:row", "请将第一排正中间那只品茗杯移入黄色盒子。", S(1, [3], 20),
  chk="s.M(s.g(name='品茗杯', row=1))")
E(1, C, "inside", "把桌上那只茶宠放进后面那个托盘。", S(1, [9], 18), chk="s.g(name='茶宠')",
  tchk="s.B(1, s.cg('托盘'))")
E(1, C, "question:count inside", "桌上一共有几只品茗杯？", N(5), chk="s.g(name='品茗杯')")
E(1, C, "question:what inside", "碗里放着什么？", W([21, 22]), chk="s.ins(19)")
E(1, C, "question:where", "那把茶夹在什么位置？", W([12]))
E(1, C, "quantity:both", "把两只闻香杯都放到黄色的盒子里。", S(2, [10, 11], 20))
E(1, C, "location:row conjunction", "将第四排左右两端的两片红色杯垫一并放入左前方托盘。",
  S(2, [14, 16], 17), chk="[s.L(1, s.g(row=4)), s.R(1, s.g(row=4))]")
E(1, C, "conjunction", "请将那把茶则和那把茶夹放进右后方的托盘里。", S(2, [12, 13], 18))
E(1, C, "exclusion location:row", "第四排的杯垫，除棕色那片以外，全部放入黄色盒子。",
  S(2, [14, 16], 20), chk="[i for i in s.g(name='杯垫', row=4) if s.obj[i]['color'] != '棕色']")
E(1, C, "quantity", "取一只白色品茗杯，放入后面的托盘。", S(1, [1, 2, 4], 18),
  ans=O("任意一只均可。"), chk="s.g(name='品茗杯', color='白色')")
E(1, C, "location:superlative", "把离你最近的那只闻香杯放进左边的托盘。", S(1, [11], 17),
  chk="s.N(s.g(name='闻香杯'))")
E(1, C, "size", "将那只小号绿色公道杯移至黄色盒子内。", S(1, [8], 20),
  chk="s.g(name='公道杯', color='绿色', size='small')")
E(1, C, "location:superlative location:row", "第三排最右边那把茶则，放到后面的托盘里。",
  S(1, [13], 18), chk="s.R(1, s.g(row=3))")
E(1, C, "size dialect:dongbei", "把那个大的白公道杯整到盒子里去。", S(1, [6], 20),
  chk="s.g(name='公道杯', size='big')")
E(1, C, "quantity:both dialect:dongbei", "那俩闻香杯都整左边托盘里，麻溜儿的。", S(2, [10, 11], 17))
E(1, C, "location:ordinal location:row", "第二排从左数第三只，也就是那只绿色公道杯，请放入左前方托盘。",
  S(1, [8], 17), chk="s.L(3, s.g(row=2))")
E(1, C, "question:what", "桌上有哪些杯垫？", W([14, 15, 16]), chk="s.g(name='杯垫')")
# d2
E(2, C, "quantity inside location:row", "请将第一排的三只绿色品茗杯依次放入左前方的黑色托盘。", S(2, [3, 5], 17),
  ans=Q("那就两只，桌上的都放。"))
E(2, C, "echo-replace inside", "把那只蓝色的茶宠放进盒子里。", S(1, [9], 20),
  ans=O("没有蓝色的？那就棕色那只。"))
E(2, C, "choice size", "把那只公道杯放到后面的托盘里。", S(1, [6], 18),
  ans=O("大的那只。", loc="第二排最左边那只。", col="白色的大号那只。", name="大号公道杯。"),
  chk="s.L(1, s.g(row=2))")
E(2, C, "choice", "把两只闻香杯都放进黑色托盘。", S(2, [10, 11], 17),
  ans=D("左前方那个。", name="左前方的黑色托盘。"))
E(2, C, "echo-replace location:ordinal location:row", "请将第三排从右数第二把、即那把棕色茶夹放入篮子内。", S(1, [12], 19), ans=D("没有篮子？那就放碗里。"), chk="s.R(2, s.g(row=3))")
E(2, C, "correction", "请将那把红色的茶夹移至黄色盒子。", S(1, [12], 20), ans=O("不对，是棕色的。"))
E(2, C, "choice location:superlative", "把那只白色品茗杯放到碗里。", S(1, [1], 19),
  ans=O("第一排最左边那只。", col="最左边那只白的。", name="最左边那只品茗杯。", size="最左边那只。"),
  chk="s.L(1, s.g(name='品茗杯', color='白色'))")
E(2, C, "correction", "将两只闻香杯放入绿色的盒子。", S(2, [10, 11], 20),
  ans=D("说错了，是黄色的盒子。"))
E(2, C, "question:count", "桌上有几只红色的茶宠？", N(0))
E(2, C, "correction question:where", "黑色的茶则在哪里？", W([13]), ans=O("不对，是黄色的。"))
E(2, C, "quantity", "把四片红色杯垫放进左边的托盘。", S(2, [14, 16], 17), ans=Q("两片就行。"))
E(2, C, "choice location:middle", "把那片杯垫放进碗里。", S(1, [15], 19),
  ans=O("棕色那片。", loc="第四排中间那片。", name="棕色的杯垫。", size="棕色那片。"),
  chk="s.M(s.g(name='杯垫'))")
E(2, C, "size dialect:dongbei", "把那个大号的绿公道杯整盒子里。", S(1, [8], 20),
  ans=O("啊，整错了，是小的，就那个绿的。", size="小的，绿的那个。"))
E(2, C, "echo-replace dialect:dongbei", "那只茶宠给我整桶里去。", S(1, [9], 18),
  ans=D("没桶啊？那整后边那个托盘里。", loc="后边那个托盘。"))
E(2, C, "correction location:compound", "将那把茶则放入右前方的盒子。", S(1, [13], 19),
  ans=D("说错了，是右前方的碗。", loc="右前方那个，白色的碗。"))
E(2, C, "conjunction correction", "请将那只绿色公道杯和那只黄色闻香杯一并放入盒子。", S(2, [8, 10], 20),
  ans=O("闻香杯是白色的，要第三排最左边那只。"), chk="[8, s.L(1, s.g(row=3))]")
E(2, C, "quantity", "把五只白色品茗杯全部放入后面的托盘。", S(3, [1, 2, 4], 18),
  ans=Q("那就三只，桌上的都放。"))
E(2, C, "location:middle choice", "将中间那只绿色品茗杯放入碗中。", S(1, [5], 19),
  ans=O("靠右那只。", col="右边那只绿的。", name="最右边的品茗杯。", size="靠右那只。"),
  chk="s.R(1, s.g(name='品茗杯', color='绿色'))")
# d3
E(3, C, "quantity inside", "绿色品茗杯放到左前方托盘。", S(2, [3, 5], 17), ans=Q("两只都放。"))
E(3, C, "plain", "请把那把茶则收起来。", S(1, [13], 20),
  ans=D("放进黄色盒子。", loc="左后方那个盒子。"))
E(3, C, "quantity:all", "杯垫，放右后方的托盘。", S(3, [14, 15, 16], 18), ans=Q("三片全放。"))
E(3, C, "size", "把那只大号公道杯拿走。", S(1, [6], 19), ans=D("放碗里。", loc="右前方的碗。") | Q("一只。"))
E(3, C, "fragment:obj", "放进后面的托盘。", S(1, [12], 18), ans=O("那把茶夹。") | Q("一把，茶夹。"))
E(3, C, "quantity fragment:des", "闻香杯。", S(2, [10, 11], 20),
  ans=Q("两只。") | D("黄色盒子。", loc="左后方。"))
E(3, C, "location:ordinal location:row", "第一排从左数第二只。", S(1, [2], 17),
  ans=D("左边的托盘。", loc="左前方。") | Q("一只。"), chk="s.L(2, s.g(row=1))")
E(3, C, "size dialect:dongbei", "把那个小白公道杯整走。", S(1, [7], 19),
  ans=D("整碗里吧。", loc="右前边那个碗。"), chk="s.g(name='公道杯', color='白色', size='small')")
E(3, C, "inside fragment:des", "茶宠。", S(1, [9], 18),
  ans=Q("一只，桌上那只。") | D("后面那个托盘。", loc="后面。"))
E(3, C, "quantity location:row", "将第四排的红色杯垫移走。", S(2, [14, 16], 17),
  ans=Q("两片都移。") | D("左前方托盘。", loc="左前方。"))
E(3, C, "correction", "茶夹——不对，是茶则，放到碗里。", S(1, [13], 19), ans=Q("一把。") | O("茶则。"))
E(3, C, "fragment:des location:row", "第二排那只绿色的。", S(1, [8], 20),
  ans=D("盒子。", loc="左后方。"), chk="s.g(color='绿色', row=2)")
E(3, C, "exclusion size", "除了大的，其余公道杯都收走。", S(2, [7, 8], 18),
  ans=D("右后方托盘。", loc="右后方。"), chk="s.g(name='公道杯', size='small')")
E(3, C, "dialect:dongbei quantity:both", "那俩红杯垫，整走。", S(2, [14, 16], 20),
  ans=D("整盒子里。", loc="左后边那盒子。"))
E(3, C, "location:superlative", "品茗杯，白色的，第一排最右边那只。", S(1, [4], 18),
  ans=D("后面的托盘。", loc="后面。") | Q("一只。"), chk="s.R(1, s.g(name='品茗杯', color='白色'))")
# d4
E(4, C, "echo-replace inside", "红色品茗杯。", S(2, [3, 5], 17),
  ans=O("没有红的？那就绿的。") | Q("两只。") | D("左前方托盘。", loc="左前方。"))
E(4, C, "quantity", "四只公道杯。", S(3, [6, 7, 8], 20),
  ans=Q("那就三只，都要。") | D("黄色盒子。", loc="左后方。"))
E(4, C, "choice location:middle", "那片杯垫。", S(1, [15], 19),
  ans=O("棕色的。", loc="中间那片。", name="棕色杯垫。", size="棕色那片。") | D("碗。", loc="右前方。"),
  chk="s.M(s.g(name='杯垫'))")
E(4, C, "choice fragment:obj", "放到托盘里。", S(1, [9], 17),
  ans=O("那只茶宠。") | Q("一只。") | D("左前方那个。", name="左前方的托盘。"))
E(4, C, "correction", "黑色的茶夹。", S(1, [12], 18),
  ans=O("棕色的，说错了。") | Q("一把。") | D("后面的托盘。", loc="后面。"))
E(4, C, "quantity dialect:dongbei", "绿公道杯整俩。", S(1, [8], 18),
  ans=Q("一个就行。") | D("后边那托盘。", loc="后边。"))
E(4, C, "echo-replace fragment:obj", "放到桶里。", S(1, [6], 20),
  ans=O("大号公道杯。") | Q("一只。") | D("没有桶就放盒子里。", loc="左后方的盒子。"))
E(4, C, "quantity", "闻香杯三只。", S(2, [10, 11], 17), ans=Q("两只。") | D("左边托盘。", loc="左边。"))
E(4, C, "location:middle choice", "中间那只闻香杯。", S(1, [10], 19),
  ans=O("左边那只。", col="左边那只白的。", name="左边的闻香杯。", size="左边那只。") | D("碗里。", loc="右前方。"),
  chk="s.L(1, s.g(name='闻香杯'))")
E(4, C, "correction", "白色茶则。", S(1, [13], 18),
  ans=O("黄的。") | Q("一把。") | D("右后方托盘。", loc="右后方。"))
E(4, C, "echo-replace dialect:dongbei", "那个蓝杯垫。", S(1, [15], 20),
  ans=O("没蓝的？那整棕的。") | D("盒子。", loc="左后边。"))
E(4, C, "quantity", "白色品茗杯，四只。", S(3, [1, 2, 4], 19), ans=Q("三只。") | D("碗。", loc="右前方。"))

# ---------------------------------------------------------------- zh_qiju 棋具桌
# d1
E(1, J, "location:ordinal location:row", "请将第一排从左数第二颗红色跳棋放入后面的红色盒子。",
  S(1, [2], 18), chk="s.L(2, s.g(name='跳棋', color='红色'))", tchk="s.B(1, s.cg('盒子'))")
E(1, J, "quantity:all inside", "把桌上的三颗红色跳棋全部放进碗里。", S(3, [1, 2, 4], 19),
  chk="s.g(name='跳棋', color='红色')")
E(1, J, "location:middle location:row", "将第一排中间那颗跳棋放入篮子。", S(1, [3], 20),
  chk="s.M(s.g(name='跳棋', row=1))")
E(1, J, "location:middle", "把三颗红色跳棋中间的那颗放进前面的盒子。", S(1, [2], 17),
  chk="s.M(s.g(name='跳棋', color='红色'))", tchk="s.F(1, s.cg('盒子'))")
E(1, J, "polysemy:orange inside", "把桌上那个橙子放进篮子里。", S(1, [10], 20), chk="s.g(name='橙子')")
E(1, J, "polysemy:orange", "将那张橙色卡片放入碗中。", S(1, [13], 19), chk="s.g(name='卡片', color='橙色')")
E(1, J, "size", "请将那张大号蓝色卡片放入后面的盒子。", S(1, [11], 18),
  chk="s.g(name='卡片', size='big')")
E(1, J, "question:count inside", "桌上有几张麻将？", N(5), chk="s.g(name='麻将')")
E(1, J, "question:what inside", "前面那个红盒子里有什么？", W([21, 22]), chk="s.ins(17)")
E(1, J, "question:where", "那台棋钟在什么位置？", W([14]))
E(1, J, "quantity:both", "把两张绿色麻将都放进碗里。", S(2, [7, 15], 19), chk="s.g(name='麻将', color='绿色')")
E(1, J, "location:row inside", "请将第二排的三张白色麻将放入后面的盒子。", S(3, [6, 8, 9], 18),
  chk="s.g(name='麻将', color='白色', row=2)")
E(1, J, "conjunction", "把那台棋钟和那颗黄色跳棋一起放进篮子。", S(2, [14, 16], 20))
E(1, J, "exclusion location:row", "除了红色的，第一排的跳棋都放进碗里。", S(2, [3, 5], 19),
  chk="[i for i in s.g(name='跳棋', row=1) if s.obj[i]['color'] != '红色']")
E(1, J, "quantity inside", "取一张白色麻将放入前面的盒子。", S(1, [6, 8, 9], 17),
  ans=O("哪张都行。"), chk="s.g(name='麻将', color='白色')")
E(1, J, "location:ordinal location:row", "第三排从右数第二张卡片，放入碗中。", S(1, [12], 19),
  chk="s.R(2, s.g(name='卡片', row=3))")
E(1, J, "dialect:dongbei polysemy:orange inside", "那个橙子整碗里去。", S(1, [10], 19))
E(1, J, "size dialect:dongbei", "那张小的蓝卡片整前边那盒子里。", S(1, [12], 17),
  chk="s.g(name='卡片', color='蓝色', size='small')")
E(1, J, "location:superlative", "把离你最近的那颗跳棋放进后面的盒子。", S(1, [3], 18),
  chk="s.N(s.g(name='跳棋'))")
E(1, J, "location:row", "请将最后一排的那张麻将放入碗中。", S(1, [15], 19), chk="s.g(name='麻将', rowb=1)")
# d2
E(2, J, "quantity inside location:row", "请将第一排的四颗红色跳棋全部移入右前方的白色碗中。", S(3, [1, 2, 4], 19), ans=Q("那就三颗。"))
E(2, J, "echo-replace", "把那颗紫色的跳棋放进篮子。", S(1, [5], 20), ans=O("没有紫色的？那就绿色那颗。"))
E(2, J, "choice size", "把那张卡片放进碗里。", S(1, [11], 19),
  ans=O("大的那张。", loc="最左边那张。", col="大的蓝卡片。", name="大号卡片。"),
  chk="s.L(1, s.g(name='卡片'))")
E(2, J, "choice inside location:row", "请将第二排的三张白色麻将一并放入红色盒子。", S(3, [6, 8, 9], 18),
  ans=D("后面那个。", name="后面的红盒子。"), chk="s.g(name='麻将', color='白色', row=2)")
E(2, J, "echo-replace location:row location:superlative", "请将第三排最右侧的那台黑色棋钟放入桶内。", S(1, [14], 20), ans=D("没有桶？那放篮子里。"), chk="s.R(1, s.g(row=3))")
E(2, J, "correction", "将那台白色棋钟放入碗中。", S(1, [14], 19), ans=O("不对，是黑色的。"))
E(2, J, "choice location:superlative", "把那颗红色跳棋放进后面的盒子。", S(1, [1], 18),
  ans=O("最左边那颗。", col="最左边那颗红的。", name="最左边那颗跳棋。", size="最左边那颗。"),
  chk="s.L(1, s.g(name='跳棋', color='红色'))")
E(2, J, "choice location:row", "把那张绿色麻将放进篮子。", S(1, [15], 20),
  ans=O("最后一排那张。", col="后排那张绿的。", name="最后一排的麻将。", size="后排那张。"),
  chk="s.B(1, s.g(name='麻将', color='绿色'))")
E(2, J, "question:count", "桌上有几颗黑色的跳棋？", N(0))
E(2, J, "correction polysemy:orange", "将那张小号橙色卡片放入绿色的碗中。", S(1, [13], 19),
  ans=D("说错了，是白色的碗。"))
E(2, J, "size polysemy:orange", "把那张大号橙色卡片放进篮子。", S(1, [13], 20),
  ans=O("哦，是小的那张。", size="小的，橙色的那张。"))
E(2, J, "quantity dialect:dongbei", "把那俩黄跳棋整碗里。", S(1, [16], 19), ans=Q("那就一个呗。"))
E(2, J, "choice dialect:dongbei", "那个红盒子，把那台棋钟整进去。", S(1, [14], 17),
  ans=D("前边那个。", name="前边那个红盒子。"))
E(2, J, "correction question:where", "蓝色的棋钟在哪里？", W([14]), ans=O("黑色的。"))
E(2, J, "location:middle choice", "把中间那张绿色麻将放进篮子。", S(1, [7], 20),
  ans=O("第二排那张。", col="第二排那张绿的。", name="第二排的绿麻将。", size="第二排那张。"),
  chk="s.F(1, s.g(name='麻将', color='绿色'))")
E(2, J, "quantity", "把五张卡片放进后面的盒子。", S(3, [11, 12, 13], 18), ans=Q("三张都放。"))
E(2, J, "echo-replace", "请将那颗白色跳棋放入前面的盒子。", S(1, [3], 17), ans=O("白的没有？那就蓝的。"))
E(2, J, "quantity:all correction dialect:dongbei inside", "桌上麻将老多了，全给我整走，整那个黑碗里。",
  S(5, [6, 7, 8, 9, 15], 19), ans=D("整差了，是白碗。", loc="右前边那个白碗。"), chk="s.g(name='麻将')")
# d3
E(3, J, "quantity inside", "红色跳棋放碗里。", S(3, [1, 2, 4], 19), ans=Q("桌上那三颗都放。"))
E(3, J, "plain", "把那台棋钟收起来。", S(1, [14], 20), ans=D("放篮子里。", loc="右后方那个篮子。"))
E(3, J, "quantity inside", "麻将，放后面的盒子。", S(5, [6, 7, 8, 9, 15], 18), ans=Q("桌上的五张全放。"))
E(3, J, "polysemy:orange fragment:des", "那张橙色的卡片。", S(1, [13], 19), ans=D("碗。", loc="右前方。"))
E(3, J, "fragment:obj", "放进篮子里。", S(1, [16], 20), ans=O("那颗黄色的跳棋。") | Q("一颗，黄的。"))
E(3, J, "quantity", "卡片。", S(3, [11, 12, 13], 17), ans=Q("三张。") | D("前面的盒子。", loc="前面那个。"))
E(3, J, "dialect:dongbei polysemy:orange inside", "桌上那个橙子，整走。", S(1, [10], 20),
  ans=D("整篮子里。", loc="右后边那个篮子。"))
E(3, J, "location:superlative location:row", "第一排最右边那颗。", S(1, [5], 18),
  ans=D("后面的盒子。", loc="后面那个。"), chk="s.R(1, s.g(row=1))")
E(3, J, "size", "把那张小号蓝色卡片拿走。", S(1, [12], 19), ans=D("碗里。", loc="右前方。"))
E(3, J, "exclusion location:row", "除了绿色的，第二排的麻将都收走。", S(3, [6, 8, 9], 20),
  ans=D("篮子。", loc="右后方。"), chk="[i for i in s.g(name='麻将', row=2) if s.obj[i]['color'] != '绿色']")
E(3, J, "correction", "把那颗蓝色跳棋——不对，绿色那颗——拿走。", S(1, [5], 17),
  ans=D("前面那个盒子。", loc="前面。"))
E(3, J, "quantity", "绿色麻将。", S(2, [7, 15], 19), ans=Q("两张都要。") | D("碗。", loc="右前方。"))
E(3, J, "dialect:dongbei location:row", "那旮沓最后一排的黄跳棋，整过来。", S(1, [16], 18),
  ans=D("整后边那红盒子里。", loc="后边那个。") | Q("一个。"))
E(3, J, "location:ordinal location:row", "第二排从左数第二张麻将。", S(1, [7], 20),
  ans=D("篮子。", loc="右后方。"), chk="s.L(2, s.g(name='麻将', row=2))")
E(3, J, "size", "大号卡片。", S(1, [11], 18), ans=Q("一张。") | D("后面的盒子。", loc="后面。"))
# d4
E(4, J, "echo-replace", "白色跳棋。", S(1, [3], 20),
  ans=O("没有白的？那就蓝的。") | Q("一颗。") | D("篮子。", loc="右后方。"))
E(4, J, "choice polysemy:orange", "那张卡片。", S(1, [13], 18),
  ans=O("橙色那张。", loc="第三排靠右那张橙色的。", size="小的，橙色的。", name="橙色卡片。")
  | D("后面的盒子。", loc="后面。"))
E(4, J, "choice fragment:obj", "放到盒子里。", S(1, [14], 17),
  ans=O("那台棋钟。") | Q("一台。") | D("前面那个。", name="前面的红盒子。"))
E(4, J, "quantity inside", "六颗红色跳棋。", S(3, [1, 2, 4], 19), ans=Q("那就三颗。") | D("碗。", loc="右前方。"))
E(4, J, "quantity dialect:dongbei", "那绿跳棋整仨。", S(1, [5], 20), ans=Q("一个就行。") | D("篮子。", loc="右后边。"))
E(4, J, "echo-replace polysemy:orange inside fragment:obj", "放进桶里。", S(1, [10], 20),
  ans=O("那个橙子。") | Q("一个。") | D("没桶就放篮子。", loc="右后方的篮子。"))
E(4, J, "choice location:row", "那张麻将。", S(1, [15], 17),
  ans=O("最后一排那张。", col="后排那张绿的。", name="最后一排的麻将。", size="后排那张。")
  | D("前面的盒子。", loc="前面。"), chk="s.g(name='麻将', rowb=1)")
E(4, J, "correction", "红色卡片。", S(2, [11, 12], 19),
  ans=O("不对，蓝色的。") | Q("两张。") | D("碗。", loc="右前方。"))
E(4, J, "echo-replace inside", "蓝色麻将。", S(3, [6, 8, 9], 18),
  ans=O("没蓝的？白的吧。") | Q("三张，桌上的都要。") | D("后面的盒子。", loc="后面。"))
E(4, J, "size polysemy:orange", "把那张大号橙色卡片拿走。", S(1, [13], 20),
  ans=O("小的，橙色那张。") | D("篮子。", loc="右后方。"))
E(4, J, "quantity", "跳棋两颗，黄色的。", S(1, [16], 17), ans=Q("一颗。") | D("前面的盒子。", loc="前面。"))
E(4, J, "correction fragment:obj", "放进蓝色的盒子。", S(1, [1], 18),
  ans=O("第一排最左边那颗跳棋。") | Q("一颗。") | D("红色的，后面那个。", loc="后面那个红盒子。"),
  chk="s.L(1, s.g(row=1))")

# ---------------------------------------------------------------- English-valued maps
# bike_bench
E(1, B, "en-values location:compound", "请将那个黄色铃铛放入右前方的垃圾桶。", S(1, [9], 19))
E(1, B, "en-values", "把那条链条放进黑色盒子里。", S(1, [13], 21))
E(1, B, "en-values conjunction", "将那个打气筒和那个车座一并放入后面的垃圾桶。", S(2, [16, 17], 20))
E(1, B, "en-values size location:superlative", "第二排最左边那个大号脚踏，放进右边的垃圾桶。", S(1, [6], 19),
  chk="s.L(1, s.g(row=2))", tchk="s.R(1, s.cg('bin'))")
E(2, B, "en-values echo-replace", "把那个蓝色的铃铛放进盒子。", S(1, [10], 21), ans=O("没有蓝的？那就银色那个。"))
E(2, B, "en-values choice", "把那条链条放进灰色垃圾桶。", S(1, [13], 20),
  ans=D("后面那个。", name="后面的灰色垃圾桶。"))
E(2, B, "en-values quantity", "把三个铃铛放进左前方的垃圾桶。", S(2, [9, 10], 18), ans=Q("两个都放。"))
E(2, B, "en-values size", "把那个银色的大号脚踏放进后面的垃圾桶。", S(1, [8], 20),
  ans=O("小的那个，银色的。", size="小的，银色那个。"))
E(3, B, "en-values quantity fragment:des", "铃铛。", S(2, [9, 10], 20),
  ans=Q("两个。") | D("后面的垃圾桶。", loc="后面。"))
E(3, B, "en-values", "把那个车座收起来。", S(1, [17], 21), ans=D("黑色盒子。", loc="右后方。"))
E(4, B, "en-values correction", "红色链条。", S(1, [13], 19),
  ans=O("黑色的，说错了。") | Q("一条。") | D("右边的垃圾桶。", loc="右边。"))
E(4, B, "en-values quantity", "铃铛三个。", S(2, [9, 10], 21), ans=Q("两个。") | D("黑盒子。", loc="右后方。"))
# aquarium_shelf
E(1, A, "en-values", "把那个粉色珊瑚放进绿色盒子。", S(1, [12], 20))
E(1, A, "en-values quantity:both polysemy:orange", "将两个橙色珊瑚都放入后面的蓝色桶。", S(2, [10, 11], 18))
E(1, A, "en-values question:what inside", "托盘里有什么？", W([21, 22]), chk="s.ins(19)")
E(1, A, "en-values size", "请将那个大号加热棒放入前面的桶里。", S(1, [6], 17), tchk="s.F(1, s.cg('bucket'))")
E(1, A, "en-values question:count inside", "桌上有几个贝壳？", N(3), chk="s.g(name='shell')")
E(2, A, "en-values echo-replace", "把那个红色珊瑚放进托盘。", S(1, [12], 19), ans=O("没有红的？那就粉色那个。"))
E(2, A, "en-values choice", "把那座城堡放进蓝色的桶里。", S(1, [13], 17), ans=D("前面那个。", name="前面的蓝色桶。"))
E(2, A, "en-values choice location:middle", "把那个珊瑚放进托盘。", S(1, [11], 19),
  ans=O("小的橙色那个。", loc="第三排中间那个珊瑚。", col="橙色的小的。", name="小号橙色珊瑚。"),
  chk="s.M(s.g(name='coral'))")
E(3, A, "en-values quantity inside", "贝壳，放进盒子里。", S(3, [5, 14, 15], 20), ans=Q("桌上的三个都放。"))
E(3, A, "en-values size", "小号加热棒。", S(1, [7], 19), ans=Q("一个。") | D("托盘。", loc="左前方。"))
E(3, A, "en-values fragment:des", "城堡。", S(1, [13], 20), ans=Q("一个。") | D("绿盒子。", loc="左后方。"))
E(4, A, "en-values correction", "蓝色城堡。", S(1, [13], 18),
  ans=O("不对，灰色的。") | Q("一个。") | D("后面的桶。", loc="后面。"))
E(4, A, "en-values quantity", "五个珊瑚。", S(3, [10, 11, 12], 17), ans=Q("三个都要。") | D("前面的桶。", loc="前面。"))
E(4, A, "en-values choice", "那个加热棒。", S(1, [7], 18),
  ans=O("小的。", loc="第二排左数第二个。", col="小的黑色那个。", name="小号加热棒。") | D("后面的桶。", loc="后面。"),
  chk="s.L(2, s.g(row=2))")
# game_table
E(1, G, "en-values polysemy:orange", "把那个橙子放进碗里。", S(1, [15], 21))
E(2, G, "en-values choice polysemy:orange", "将那个橙子放入棕色盒子。", S(1, [15], 20),
  ans=D("右边那个。", name="右边的棕色盒子。"))
E(3, G, "en-values polysemy:orange fragment:des", "橙子。", S(1, [15], 22),
  ans=Q("一个。") | D("黑色托盘。", loc="右后方。"))
E(4, G, "en-values echo-replace polysemy:orange fragment:obj", "放到篮子里去。", S(1, [15], 21),
  ans=O("那个橙子。") | Q("一个。") | D("没篮子？那放碗里。", loc="左后方的碗。"))
