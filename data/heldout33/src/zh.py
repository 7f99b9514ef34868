"""Chinese episodes, typed by hand, written on their own (not translated from en.py).
Register: young people's online Chinese (木有, 肿么, 酱紫, 滴, 嗯嗯, 哈, 亲, 好滴, 啥), with an
occasional phone homophone typo (在/再, 的/得/地)."""
from common import A, D, L, O, P, Q, R, S, W, Y, Table, cnt, objs, sort

E = Table("zh")

# ---------------------------------------------------------------- zh_wucan (儿童午餐盒打包台)
# 1-5 果冻 红/橙/红/红/绿; 6 大白酸奶, 7 小白, 8 小粉; 9 红香肠; 10,11 黄奶酪; 12 橙子; 13 绿海苔.
# 14 粉碗 左前 (内有 18 红果冻, 19 黄奶酪); 15 蓝盒子 右前; 16 蓝盒子 右后; 17 白篮子 左后.

# d1
E(1, W, "亲 把那个粉色滴酸奶放到粉碗里哈", {}, sort(1, [8], 14), "plain")
E(1, W, "帮我把那个大滴白酸奶放进白篮子 谢谢亲", {}, sort(1, [6], 17), "size polite")
E(1, W, "红果冻都放到后面那个盒子里", Q("都要"), sort(3, [1, 3, 4], 16), "quantity:all inside",
  [("set", dict(name="果冻", color="红色")), ("des", "back", 1, dict(name="盒子"))])
E(1, W, "中间那个红果冻放再前面的盒子里", {}, sort(1, [3], 15), "location:middle typo inside",
  [("obj", "middle", 1, dict(name="果冻", color="红色")), ("des", "front", 1, dict(name="盒子"))])
E(1, W, "那根香肠放碗里哈", {}, sort(1, [9], 14), "plain")
E(1, W, "两个奶酪都放白篮子里 好滴", {}, sort(2, [10, 11], 17), "quantity:both inside",
  [("set", dict(name="奶酪"))])
E(1, W, "拿一个红果冻放到粉碗里", O("随便哪个都行"), sort(1, [1, 3, 4], 14), "quantity inside")
E(1, W, "把那个橙子放到前面那个蓝盒子里", {}, sort(1, [12], 15), "polysemy:orange")
E(1, W, "那个橙色滴果冻放后面的盒子里 谢啦", {}, sort(1, [2], 16), "polysemy:orange")
E(1, W, "把那个小得白酸奶放篮子里", {}, sort(1, [7], 17), "size typo",
  [("set", dict(name="酸奶", color="白色", size="small"))])
E(1, W, "那包海苔和那根香肠一起放到后面滴盒子", {}, sort(2, [13, 9], 16), "conjunction")
E(1, W, "桌上有几个红果冻呀", {}, cnt(3), "question:count inside")
E(1, W, "碗里有啥", {}, objs([18, 19]), "question:what inside")
E(1, W, "奶酪在哪儿呢", {}, objs([10, 11, 19]), "question:where inside", [("all", dict(name="奶酪"))])
E(1, W, "最左边那个果冻放篮子里", {}, sort(1, [1], 17), "location:superlative",
  [("obj", "left", 1, dict(name="果冻"))])
E(1, W, "离你最近滴那个果冻放到前面的盒子里", {}, sort(1, [3], 15), "location:superlative",
  [("obj", "near", 1, dict(name="果冻"))])
E(1, W, "从右数第二个果冻放粉碗里哈", {}, sort(1, [4], 14), "location:ordinal",
  [("obj", "right", 2, dict(name="果冻"))])
E(1, W, "第二排最右边那个放到后面的蓝盒子", {}, sort(1, [9], 16), "location:row location:superlative",
  [("obj", "right", 1, dict(row=2))])
E(1, W, "桌上的酸奶全部放白篮子里", Q("全部"), sort(3, [6, 7, 8], 17), "quantity:all",
  [("set", dict(name="酸奶"))])
E(1, W, "除了红滴 其他果冻都放篮子里", Q("就那两个"), sort(2, [2, 5], 17), "exclusion inside")
E(1, W, "帮我把那个绿果冻和那包海苔放碗里", {}, sort(2, [5, 13], 14), "conjunction")
E(1, W, "桌上一共有几个酸奶", {}, cnt(3), "question:count")

# d2
E(2, W, "把那个紫色滴果冻放碗里", O("木有紫的啊？那就绿滴吧"), sort(1, [5], 14), "echo-replace")
E(2, W, "那个酸奶放后面盒子里", O("粉色那个"), sort(1, [8], 16), "choice fragment:obj")
E(2, W, "把那个红果冻放篮子里", O("最右边滴那个"), sort(1, [4], 17), "choice location:superlative inside",
  [("obj", "right", 1, dict(name="果冻", color="红色"))])
E(2, W, "帮我把那根香肠放到蓝盒子里", D("嗯嗯 前面那个"), sort(1, [9], 15), "choice fragment:des")
E(2, W, "四个奶酪都放碗里", Q("只有两个啊 那就两个吧"), sort(2, [10, 11], 14), "quantity echo-replace inside")
E(2, W, "把那个橙子放桶里", D("木有桶啊 酱紫 放白篮子吧"), sort(1, [12], 17), "echo-replace polysemy:orange")
E(2, W, "那个大滴粉酸奶放前面盒子", O("哦 是小滴 就那个粉的"), sort(1, [8], 15), "size correction")
E(2, W, "中间那个奶酪放篮子里", O("左边那个"), sort(1, [10], 17), "location:middle choice inside")
E(2, W, "黄色那个放碗里", O("右边滴那个"), sort(1, [11], 14), "choice",
  [("obj", "right", 1, dict(color="黄色"))])
E(2, W, "红色滴那个放后面的盒子", O("香肠"), sort(1, [9], 16), "choice fragment:obj")
E(2, W, "碗里有几个橙子", {}, cnt(0), "question:count inside")
E(2, W, "蓝色的果冻在哪", O("说错了 是绿滴"), objs([5]), "question:where correction")
E(2, W, "把三个绿果冻放到篮子里", Q("那就一个"), sort(1, [5], 17), "quantity")
E(2, W, "把那个橙子放到红盒子里", D("哦 蓝滴 前面那个"), sort(1, [12], 15),
  "correction fragment:des polysemy:orange")
E(2, W, "那个绿色滴放白篮子", O("海苔"), sort(1, [13], 17), "choice fragment:obj")
E(2, W, "把那个小酸奶放碗里 不对 放前面的盒子里", O("白色滴"), sort(1, [7], 15), "choice correction size")
E(2, W, "把桌上的果冻都放到黄盒子里", D("肿么木有黄的 那就后面那个蓝盒子"), sort(5, [1, 2, 3, 4, 5], 16),
  "quantity:all echo-replace inside", [("set", dict(name="果冻"))])
E(2, W, "那个橙色滴放碗里", O("果冻"), sort(1, [2], 14), "choice polysemy:orange fragment:obj")

# d3
E(3, W, "红果冻放篮子里", Q("三个都要"), sort(3, [1, 3, 4], 17), "quantity inside")
E(3, W, "把那个橙子收一下", D("放碗里"), sort(1, [12], 14), "polysemy:orange")
E(3, W, "那根香肠", D("后面的盒子"), sort(1, [9], 16), "fragment:des")
E(3, W, "奶酪放前面那个盒子", Q("好滴 两个"), sort(2, [10, 11], 15), "quantity inside")
E(3, W, "帮我放个东西到篮子里", A(O("那包海苔"), Q("一个")), sort(1, [13], 17), "fragment:obj")
E(3, W, "酸奶放碗里", Q("全部"), sort(3, [6, 7, 8], 14), "quantity")
E(3, W, "那个大滴白酸奶帮我收起来呗", D("放再后面的蓝盒子"), sort(1, [6], 16), "size typo")
E(3, W, "拿一个红果冻", A(D("前面的盒子"), O("随便哪个")), sort(1, [1, 3, 4], 15), "quantity inside")
E(3, W, "海苔", A(Q("一个"), D("放粉碗")), sort(1, [13], 14), "fragment:obj")
E(3, W, "最右边那个果冻收了吧", D("白篮子"), sort(1, [5], 17), "location:superlative",
  [("obj", "right", 1, dict(name="果冻"))])
E(3, W, "果冻放到后面的盒子", Q("都要"), sort(5, [1, 2, 3, 4, 5], 16), "quantity inside")
E(3, W, "把那个小滴粉色酸奶拿走", D("放篮子里"), sort(1, [8], 17), "size")
E(3, W, "亲 绿色滴果冻帮我收一下哈", A(Q("一个"), D("后面滴盒子")), sort(1, [5], 16), "quantity")

# d4
E(4, W, "那个果冻", A(O("橙色滴那个"), D("后面滴盒子")), sort(1, [2], 16), "choice polysemy:orange")
E(4, W, "紫果冻放碗里", A(O("木有紫的？那就绿滴"), Q("一个")), sort(1, [5], 14), "echo-replace")
E(4, W, "五个奶酪", A(Q("那就两个"), D("白篮子")), sort(2, [10, 11], 17), "quantity inside")
E(4, W, "那个酸奶", A(O("大滴"), D("前面那个蓝盒子")), sort(1, [6], 15), "choice size")
E(4, W, "黄色滴那个", A(O("左边那个"), D("碗")), sort(1, [10], 14), "choice")
E(4, W, "橙子放桶里", A(Q("一个"), D("那放篮子里吧")), sort(1, [12], 17), "echo-replace polysemy:orange")
E(4, W, "中间滴奶酪", A(O("右边滴"), D("前面的盒子")), sort(1, [11], 15), "location:middle choice inside")
E(4, W, "那个红色滴", A(O("香肠"), D("后面盒子")), sort(1, [9], 16), "choice fragment:obj")
E(4, W, "两个橙子", A(Q("哦 就一个"), D("粉碗")), sort(1, [12], 14), "quantity polysemy:orange")
E(4, W, "那个大得粉酸奶", A(O("小滴那个"), D("后面的盒子")), sort(1, [8], 16), "size correction typo")
E(4, W, "那个白酸奶", A(O("小滴"), D("碗")), sort(1, [7], 14), "choice size")

# ---------------------------------------------------------------- zh_yaodian (药店柜台)
# 1-4 胶囊 红/白/红/红; 5 大绿喷雾, 6 小绿, 7 小白; 8 蓝退热贴; 9-11 白绷带; 12 棕碘伏;
# 13 黄维生素, 14 橙维生素. 15 绿托盘 左前 (内有 19 红胶囊, 20 白绷带); 16 黄桶 右前;
# 17 白篮子 左后; 18 白篮子 右后.

# d1
E(1, Y, "亲 把那瓶碘伏放黄桶里", {}, sort(1, [12], 16), "plain")
E(1, Y, "那个大滴绿喷雾放左边滴篮子", {}, sort(1, [5], 17), "size",
  [("des", "left", 1, dict(name="篮子"))])
E(1, Y, "红胶囊都放托盘里哈", Q("都放"), sort(3, [1, 3, 4], 15), "quantity:all inside",
  [("set", dict(name="胶囊", color="红色"))])
E(1, Y, "中间那个绷带放右边滴篮子", {}, sort(1, [10], 18), "location:middle inside",
  [("obj", "middle", 1, dict(name="绷带")), ("des", "right", 1, dict(name="篮子"))])
E(1, Y, "那包退热贴放桶里", {}, sort(1, [8], 16), "plain")
E(1, Y, "两个维生素都放再托盘里", {}, sort(2, [13, 14], 15), "quantity:both typo")
E(1, Y, "拿一个红胶囊放右边篮子", O("随便"), sort(1, [1, 3, 4], 18), "quantity inside")
E(1, Y, "那个白胶囊放再桶里", {}, sort(1, [2], 16), "typo")
E(1, Y, "那个小滴白喷雾放左边篮子 谢谢亲", {}, sort(1, [7], 17), "size polite")
E(1, Y, "那瓶橙色滴维生素放托盘", {}, sort(1, [14], 15), "plain")
E(1, Y, "桌上有几个绷带", {}, cnt(3), "question:count inside")
E(1, Y, "托盘里有啥呀", {}, objs([19, 20]), "question:what inside")
E(1, Y, "红胶囊在哪", {}, objs([1, 3, 4, 19]), "question:where inside",
  [("all", dict(name="胶囊", color="红色"))])
E(1, Y, "最右边那个胶囊放到左边的篮子", {}, sort(1, [4], 17), "location:superlative",
  [("obj", "right", 1, dict(name="胶囊"))])
E(1, Y, "离你最近滴那个红胶囊放桶里", {}, sort(1, [3], 16), "location:superlative",
  [("obj", "near", 1, dict(name="胶囊", color="红色"))])
E(1, Y, "从左数第二个胶囊放右边滴篮子", {}, sort(1, [2], 18), "location:ordinal",
  [("obj", "left", 2, dict(name="胶囊"))])
E(1, Y, "第三排最右边那个放托盘", {}, sort(1, [12], 15), "location:row location:superlative",
  [("obj", "right", 1, dict(row=3))])
E(1, Y, "后面一排的全部放左边篮子", Q("两个都放"), sort(2, [13, 14], 17), "location:row quantity:all",
  [("set", dict(row=4))])
E(1, Y, "两个小喷雾都放右边滴篮子里", {}, sort(2, [6, 7], 18), "size quantity:both",
  [("set", dict(name="喷雾", size="small"))])
E(1, Y, "那包退热贴和那瓶碘伏一起放左边篮子", {}, sort(2, [8, 12], 17), "conjunction")
E(1, Y, "桌上一共几个喷雾", {}, cnt(3), "question:count")
E(1, Y, "除了白滴 别的胶囊都放右边篮子", Q("三个都放"), sort(3, [1, 3, 4], 18), "exclusion inside")
E(1, Y, "把那个白胶囊放左边篮子 哦不 放托盘", {}, sort(1, [2], 15), "correction")

# d2
E(2, Y, "那个紫色胶囊放桶里", O("木有紫滴？那白滴吧"), sort(1, [2], 16), "echo-replace")
E(2, Y, "那瓶碘伏放白篮子", D("右边那个"), sort(1, [12], 18), "choice fragment:des")
E(2, Y, "那个喷雾放托盘里", O("白色滴那个"), sort(1, [7], 15), "choice")
E(2, Y, "五个红胶囊放左边篮子", Q("那三个吧"), sort(3, [1, 3, 4], 17), "quantity inside")
E(2, Y, "那包退热贴放碗里", D("木有碗啊 那放黄桶"), sort(1, [8], 16), "echo-replace")
E(2, Y, "中间那个胶囊放桶里", O("白色那个"), sort(1, [2], 16), "location:middle choice")
E(2, Y, "那个绷带放右边篮子", O("最左边滴"), sort(1, [9], 18), "choice location:superlative inside",
  [("obj", "left", 1, dict(name="绷带"))])
E(2, Y, "那个小喷雾放左边得篮子", O("绿滴"), sort(1, [6], 17), "choice size typo")
E(2, Y, "白色滴那个放托盘", O("白胶囊"), sort(1, [2], 15), "choice fragment:obj")
E(2, Y, "那个大滴白喷雾放桶里", O("哦 小滴 就那个白滴"), sort(1, [7], 16), "size correction")
E(2, Y, "黄桶里有几个绷带", {}, cnt(0), "question:count inside")
E(2, Y, "紫色滴维生素在哪", O("哦 是橙色滴"), objs([14]), "question:where correction")
E(2, Y, "三个碘伏都放右边篮子", Q("哦 就一个 那放吧"), sort(1, [12], 18), "quantity")
E(2, Y, "那瓶橙色滴维生素放红篮子", D("说错了 白滴 左边那个"), sort(1, [14], 17), "correction fragment:des")
E(2, Y, "那个绿色滴放桶里", O("大滴那个"), sort(1, [5], 16), "choice size")
E(2, Y, "那个红胶囊放桶里 不对 右边篮子", O("最左边那个"), sort(1, [1], 18), "choice correction inside",
  [("obj", "left", 1, dict(name="胶囊", color="红色"))])
E(2, Y, "那个白绷带放白篮子", A(O("中间那个"), D("左边滴")), sort(1, [10], 17),
  "choice location:middle fragment:des inside", [("obj", "middle", 1, dict(name="绷带", color="白色"))])
E(2, Y, "那个喷雾放白篮子", A(O("小滴绿色那个"), D("左边那个")), sort(1, [6], 17), "choice size fragment:des")

# d3
E(3, Y, "红胶囊放右边篮子", Q("全部"), sort(3, [1, 3, 4], 18), "quantity inside")
E(3, Y, "那瓶碘伏收一下", D("放黄桶"), sort(1, [12], 16), "plain")
E(3, Y, "绷带", A(Q("三个都要"), D("左边篮子")), sort(3, [9, 10, 11], 17), "fragment:obj quantity inside",
  [("set", dict(name="绷带"))])
E(3, Y, "帮我放个东西进托盘", A(O("那包退热贴"), Q("一个")), sort(1, [8], 15), "fragment:obj")
E(3, Y, "维生素放桶里", Q("嗯嗯 两个都要"), sort(2, [13, 14], 16), "quantity")
E(3, Y, "那个大喷雾肿么办 帮我收了", D("放右边篮子"), sort(1, [5], 18), "size")
E(3, Y, "拿个胶囊", A(O("随便哪个"), Q("一个"), D("托盘")), sort(1, [1, 2, 3, 4], 15), "quantity inside")
E(3, Y, "绿喷雾放左边篮子", Q("两个都"), sort(2, [5, 6], 17), "quantity")
E(3, Y, "那个白色滴小喷雾", D("桶"), sort(1, [7], 16), "size fragment:des")
E(3, Y, "最右边那个胶囊", D("右边滴篮子"), sort(1, [4], 18), "location:superlative")
E(3, Y, "后面一排滴东西放托盘", Q("都放"), sort(2, [13, 14], 15), "location:row quantity")
E(3, Y, "那包退热贴拿走", D("左边的篮子"), sort(1, [8], 17), "plain")
E(3, Y, "维生素 橙色那瓶", D("左边篮子"), sort(1, [14], 17), "fragment:obj")

# d4
E(4, Y, "那个胶囊", A(O("白色滴"), D("桶")), sort(1, [2], 16), "choice")
E(4, Y, "紫色胶囊", A(O("木有紫滴？那红滴"), Q("三个"), D("右边篮子")), sort(3, [1, 3, 4], 18),
  "echo-replace inside")
E(4, Y, "四个碘伏", A(Q("一个就行"), D("托盘")), sort(1, [12], 15), "quantity")
E(4, Y, "那个小喷雾", A(O("绿色那个"), D("黄桶")), sort(1, [6], 16), "choice size")
E(4, Y, "中间滴胶囊", A(O("右边数第二个"), D("桶")), sort(1, [3], 16), "location:middle location:ordinal choice",
  [("obj", "right", 2, dict(name="胶囊"))])
E(4, Y, "绷带放碗里", A(Q("两个"), D("木有碗啊 酱紫 放右边篮子吧")), sort(2, [9, 10, 11], 18),
  "quantity echo-replace inside")
E(4, Y, "那个白色滴", A(O("绷带 中间那个"), D("桶")), sort(1, [10], 16), "choice fragment:obj location:middle")
E(4, Y, "那个大滴白喷雾", A(O("小滴那个"), D("托盘")), sort(1, [7], 15), "size correction")
E(4, Y, "两瓶碘伏", A(Q("哦 一瓶"), D("右边篮子")), sort(1, [12], 18), "quantity")
E(4, Y, "白绷带放黄篮子", A(Q("三个都放"), D("木有黄滴？那右边那个白篮子")), sort(3, [9, 10, 11], 18),
  "quantity echo-replace inside")
E(4, Y, "退热贴 蓝滴 两包", A(Q("哦 一包"), D("托盘")), sort(1, [8], 15), "quantity")

# ---------------------------------------------------------------- English-valued maps
# railway_layout: 车厢 wagon, 火车头 locomotive, 信号灯 signal, 人偶 figurine, 树 tree; 垃圾桶 bin.
E(1, R, "把那个绿色滴车厢放灰色垃圾桶里", {}, sort(1, [2], 18), "en-values")
E(1, R, "红车厢都放右边滴盒子", Q("都放"), sort(3, [1, 3, 4], 14), "en-values quantity:all inside")
E(1, R, "那个大黑火车头放托盘里哈", {}, sort(1, [5], 15), "en-values size")
E(1, R, "那个信号灯放左边盒子", {}, sort(1, [8], 13), "en-values")
E(1, R, "绿托盘里有啥东东", {}, objs([16, 17]), "en-values question:what inside")
E(2, R, "那个火车头放垃圾桶", O("绿滴那个"), sort(1, [7], 18), "en-values choice")
E(2, R, "那个信号灯放红盒子", D("右边那个"), sort(1, [8], 14), "en-values choice fragment:des")
E(2, R, "那个蓝车厢放托盘", O("木有蓝滴？那绿滴"), sort(1, [2], 15), "en-values echo-replace")
E(3, R, "黄色人偶放左边盒子", Q("两个"), sort(2, [9, 11], 13), "en-values quantity")
E(3, R, "那棵树收一下", D("灰垃圾桶"), sort(1, [12], 18), "en-values")
E(3, R, "那个小滴黑火车头", D("右边盒子"), sort(1, [6], 14), "en-values size fragment:des")
E(4, R, "那个黄人偶", A(O("左边滴"), D("托盘")), sort(1, [9], 15), "en-values choice")
E(4, R, "五个红车厢", A(Q("三个"), D("左边盒子")), sort(3, [1, 3, 4], 13), "en-values quantity inside")

# seed_bench: 标签 tag, 树苗 sapling, 喷壶 mister.
E(1, S, "那棵树苗放再绿桶里", {}, sort(1, [9], 16), "en-values typo")
E(1, S, "黄标签都放前面滴托盘", Q("都放"), sort(2, [2, 5], 13), "en-values quantity:all",
  [("des", "front", 1, dict(name="tray"))])
E(1, S, "那个白喷壶放白篮子", {}, sort(1, [11], 15), "en-values")
E(1, S, "桌上有几个白标签", {}, cnt(3), "en-values question:count inside")
E(2, S, "那个喷壶放后面滴托盘", O("绿滴"), sort(1, [10], 14), "en-values choice")
E(2, S, "那个红标签放篮子", O("木有红滴？那左边那个黄滴"), sort(1, [2], 15), "en-values echo-replace")
E(2, S, "那棵树苗放黑托盘", D("前面那个"), sort(1, [9], 13), "en-values choice fragment:des")
E(2, S, "六个标签放桶里", Q("五个"), sort(5, [1, 2, 3, 4, 5], 16), "en-values quantity inside")
E(3, S, "白标签放后面滴托盘", Q("全部"), sort(3, [1, 3, 4], 14), "en-values quantity inside")
E(3, S, "那个绿喷壶拿走", D("白篮子"), sort(1, [10], 15), "en-values")
E(4, S, "那个白标签", A(O("中间那个"), D("桶")), sort(1, [3], 16), "en-values choice location:middle inside",
  [("obj", "middle", 1, dict(name="tag", color="white"))])
E(4, S, "紫喷壶", A(O("木有紫滴 那白滴"), Q("一个"), D("前面托盘")), sort(1, [11], 13), "en-values echo-replace")

# pharmacy_counter: 药丸 pill, 洗手液 sanitizer.
E(1, P, "那个蓝药丸放白垃圾桶", {}, sort(1, [14], 19), "en-values")
E(1, P, "那瓶洗手液放粉色篮子", {}, sort(1, [9], 16), "en-values")
E(2, P, "那瓶洗手液放蓝托盘", D("后面那个"), sort(1, [9], 18), "en-values choice fragment:des")
E(3, P, "药丸放前面那个托盘", Q("两个都"), sort(2, [14, 15], 17), "en-values quantity")
E(4, P, "那个药丸", A(O("白滴"), D("垃圾桶")), sort(1, [15], 19), "en-values choice")

ROWS = E.rows
