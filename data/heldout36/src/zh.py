# Chinese episodes of blind set 36, typed by hand in Singapore/Malaysian Mandarin with English
# code-switching (lah/leh/lor, 酱 = 这样, 罢了 = 而已, 几多, 粒, boleh, cincai).  Written on their own,
# not translated from en.py.  Same table format as en.py.
from tab import E, S, N, W

A = "zh_anjiantai"
# loose: 护照 1 红 .24 / 2 蓝 .10 / 3 绿 -.04 / 4 红 -.18 / 5 红 -.32 (front row)
#        钱包 6 大黑 / 7 小黑 / 8 小棕, 手表 9 银 (row 2); 充电宝 10 白 / 11 黑, 打火机 12 红, 墨镜 13 黑 (row 3)
# containers: 14 蓝盒子 front left, 15 红垃圾桶 front right, 16 灰托盘 back left, 17 灰托盘 back right
# inside: 18 红护照, 19 银手表 (盒子 14); 20 黑皮带 (托盘 16)

# ---- d1
E(1, A, "plain", "帮我把那本蓝色的护照放进盒子里 lah", S(1, [2], 14))
E(1, A, "size", "大的那个钱包，拿去左边的托盘", S(1, [6], 16))
E(1, A, "quantity:all inside codeswitch", "红色的护照全部放进右边的 tray 啦", S(3, [1, 4, 5], 17),
  qty="全部啦，三本")
E(1, A, "location:middle", "中间那本护照，放去垃圾桶", S(1, [3], 15), chk=("mid", "护照", {}))
E(1, A, "location:middle", "红色护照里面中间那本，拿去蓝色盒子", S(1, [4], 14),
  chk=("mid", "护照", {"color": "红色"}))
E(1, A, "location:ordinal", "从左边数过来第二本护照，放进左边托盘", S(1, [2], 16), chk=("lr", "护照", {}, 2))
E(1, A, "location:superlative", "最靠近你的那本护照放进右边的托盘", S(1, [3], 17), chk=("near", "护照", {}))
E(1, A, "question:count inside", "桌上有几多本红色的护照？", N(3))
E(1, A, "question:what inside", "蓝色盒子里面有什么东西？", W([18, 19]))
E(1, A, "question:where", "那个打火机在哪里？", W([12]))
E(1, A, "quantity", "拿一本红色的护照放进垃圾桶", S(1, [1, 4, 5], 15))
E(1, A, "quantity:both", "两个充电宝都放去左边的托盘 lor", S(2, [10, 11], 16))
E(1, A, "exclusion", "除了红色的，其他护照全部放进盒子", S(2, [2, 3], 14), qty="那两本啦")
E(1, A, "conjunction inside", "那只手表和那副墨镜放进右边的托盘", S(2, [9, 13], 17))
E(1, A, "correction size", "那个小的黑色钱包，放进垃圾桶，哦不是，放进蓝色的盒子", S(1, [7], 14))
E(1, A, "plain", "那个黑色的充电宝放去右边的托盘", S(1, [11], 17))
E(1, A, "question:count inside", "左边托盘里面有几样东西？", N(1))
E(1, A, "location:superlative", "最右边那本护照拿去左边的托盘", S(1, [5], 16), chk=("lr", "护照", {}, -1))
E(1, A, "plain codeswitch", "那副墨镜，放进盒子 boleh?", S(1, [13], 14))
E(1, A, "question:where inside", "手表都在哪里？", W([9, 19]))

# ---- d2
E(2, A, "echo-replace", "把那本黄色的护照放进盒子", S(1, [3], 14), obj="没有黄色的哦？酱拿绿色那本啦")
E(2, A, "choice location:superlative", "红色的那本护照放进垃圾桶", S(1, [1], 15),
  chk=("lr", "护照", {"color": "红色"}, 1), obj="最左边那本", col="红色的，最左边那本",
  name="最左边那本红色护照")
E(2, A, "quantity", "四个充电宝放去左边托盘", S(2, [10, 11], 16), qty="两个罢了，全部啦")
E(2, A, "size", "那个大的棕色钱包放进盒子", S(1, [8], 14), obj="小的啦，棕色那个")
E(2, A, "echo-replace", "那副墨镜放进篮子", S(1, [13], 17), des="没有篮子？那放右边的托盘 lor")
E(2, A, "choice", "那个打火机拿去托盘", S(1, [12], 17), des="右边那个啦")
E(2, A, "echo-replace codeswitch", "那个 iPad 放进垃圾桶", S(1, [11], 15),
  obj="没有 iPad 啊？那拿黑色的充电宝")
E(2, A, "correction inside", "那只手表放进黄色的盒子", S(1, [9], 14), des="不是黄色啦，蓝色的盒子")
E(2, A, "location:middle choice", "中间那个充电宝放去垃圾桶", S(1, [10], 15), obj="白色那个",
  name="白色的充电宝")
E(2, A, "choice size", "那个黑色的钱包，放去右边的托盘", S(1, [7], 17),
  obj="小的那个", loc="小的，右边那个", col="黑色小的那个")
E(2, A, "question:count", "有几多个紫色的打火机？", N(0))
E(2, A, "question:where correction", "那副白色的墨镜在哪里？", W([13]), obj="讲错了，黑色的墨镜")
E(2, A, "quantity inside", "六本护照放进右边的托盘", S(5, [1, 2, 3, 4, 5], 17), qty="那五本全部啦")
E(2, A, "choice fragment:obj", "黑色的那个放进盒子", S(1, [13], 14), obj="黑色的墨镜", name="墨镜")
E(2, A, "correction", "那个白色的充电宝放去绿色的托盘", S(1, [10], 16),
  des="不是绿色的，灰色的，左边那个")
E(2, A, "choice", "那个钱包放进垃圾桶", S(1, [8], 15), obj="棕色那个")
E(2, A, "echo-replace inside", "把那条皮带放进盒子", S(1, [13], 14),
  obj="哦，皮带已经在托盘里了？酱把墨镜放进去啦")

# ---- d3
E(3, A, "plain quantity", "我要红色的护照", S(2, [1, 4, 5], 17), qty="两本", des="右边的托盘")
E(3, A, "fragment:obj size", "那个大钱包", S(1, [6], 14), des="放进盒子里面")
E(3, A, "quantity", "充电宝放去垃圾桶", S(2, [10, 11], 15), qty="两个都要")
E(3, A, "fragment:obj inside", "银色的那个，放左边托盘", S(1, [9], 16), obj="银色的手表", name="手表")
E(3, A, "fragment:des", "打火机拿走", S(1, [12], 15), des="丢进垃圾桶啦", qty="一个")
E(3, A, "location:row quantity", "前面那排护照", S(5, [1, 2, 3, 4, 5], 16), qty="全部啦，五本",
  des="左边的托盘")
E(3, A, "polite", "那个棕色的钱包，麻烦帮我拿一下", S(1, [8], 17), des="右边托盘 lah")
E(3, A, "fragment:obj", "蓝色的护照", S(1, [2], 15), qty="一本罢了", des="垃圾桶")
E(3, A, "location:ordinal", "从左边数第二个钱包", S(1, [7], 14), chk=("lr", "钱包", {}, 2),
  qty="一个", des="放进盒子")
E(3, A, "location:row quantity", "红色的东西，前面那排的", S(3, [1, 4, 5], 17), qty="全部三本",
  name="护照", des="右边托盘")
E(3, A, "location:superlative", "最左边那本护照，拿去放", S(1, [1], 14), chk=("lr", "护照", {}, 1),
  des="盒子啦")
E(3, A, "conjunction fragment:obj", "墨镜和打火机", S(2, [12, 13], 16), qty="各一个，两样",
  des="左边的托盘")
E(3, A, "fragment:obj", "黑色的充电宝", S(1, [11], 17), qty="一个", des="那个灰色托盘，右边的")
E(3, A, "size quantity", "小的钱包", S(2, [7, 8], 15), qty="两个都要", des="垃圾桶")

# ---- d4
E(4, A, "echo-replace quantity", "我要紫色的护照", S(3, [1, 4, 5], 15), obj="没有紫色的？那拿红色的咯",
  qty="三本全部", des="垃圾桶")
E(4, A, "choice size", "那个小钱包", S(1, [7], 16), obj="黑色那个", name="黑色的小钱包",
  des="左边的托盘")
E(4, A, "quantity", "五个充电宝", S(2, [10, 11], 14), qty="哦，两个罢了", des="盒子")
E(4, A, "echo-replace quantity", "充电宝拿去碗", S(2, [10, 11], 15), qty="全部",
  des="没有碗哦？酱放去垃圾桶啦")
E(4, A, "choice location:superlative", "那本红色护照", S(1, [5], 14),
  chk=("lr", "护照", {"color": "红色"}, -1), obj="最右边那本", des="盒子里面")
E(4, A, "location:middle choice size", "中间的钱包，黑色的", S(1, [6], 17), obj="大的那个",
  name="大的黑色钱包", des="右边的托盘")
E(4, A, "correction", "银色的打火机", S(1, [12], 17), obj="不是啦，红色的打火机", qty="一个",
  des="右边托盘")
E(4, A, "choice fragment:obj", "红色的那个", S(1, [12], 15), obj="打火机，红色那个", name="打火机",
  des="垃圾桶")
E(4, A, "choice", "钱包放去托盘", S(1, [6], 16), qty="一个，大的那个", obj="大的那个",
  des="左边的")
E(4, A, "echo-replace inside", "皮带", S(1, [9], 14), obj="在托盘里了哦？那拿手表", name="手表",
  qty="一个", des="盒子")
E(4, A, "echo-replace", "蓝色钱包", S(1, [8], 16), obj="没有蓝色？棕色的那个啦", qty="一个",
  des="左边托盘")
E(4, A, "quantity", "三副墨镜", S(1, [13], 15), qty="一副罢了", des="垃圾桶")

P = "zh_mianbaotan"
# loose: 餐包 1 白 .24 / 2 棕 .10 / 3 白 -.04 / 4 白 -.18 (front row)
#        芝士 5 大黄 / 6 小黄 / 7 小白, 贝果 8 棕 (row 2); 牛角包 9 黄 .20 / 10 黄 .05, 法棍 11 棕, 果酱 12 红 (row 3)
# containers: 13 棕篮子 front left, 14 棕篮子 back left, 15 白托盘 front right, 16 红盒子 back right
# inside: 19 棕餐包 (篮子 13); 17 棕贝果, 18 小白芝士 (托盘 15)

# ---- d1
E(1, P, "plain inside", "把那粒棕色的餐包放进前面的篮子 lah", S(1, [2], 13))
E(1, P, "size", "大块的芝士放去托盘", S(1, [5], 15), qty="一块")
E(1, P, "quantity:all", "白色的餐包全部放进红色的盒子", S(3, [1, 3, 4], 16))
E(1, P, "location:middle", "白色餐包中间那粒，拿去后面的篮子", S(1, [3], 14),
  chk=("mid", "餐包", {"color": "白色"}))
E(1, P, "location:ordinal", "从右边数第三粒餐包放进托盘", S(1, [2], 15), chk=("lr", "餐包", {}, -3))
E(1, P, "location:superlative", "离你最近那粒餐包，放去盒子", S(1, [3], 16), chk=("near", "餐包", {}))
E(1, P, "question:count", "有几多个牛角包？", N(2))
E(1, P, "question:what inside", "托盘上面有什么？", W([17, 18]))
E(1, P, "question:where", "那条法棍在哪里？", W([11]))
E(1, P, "quantity", "一个牛角包放进后面的篮子", S(1, [9, 10], 14))
E(1, P, "quantity:both size inside", "两块小的芝士都放去前面的篮子", S(2, [6, 7], 13))
E(1, P, "exclusion size", "除了大的，其他芝士都放进盒子", S(2, [6, 7], 16), qty="那两块小的")
E(1, P, "conjunction inside", "那个贝果和那瓶果酱放去托盘啦", S(2, [8, 12], 15))
E(1, P, "correction", "那瓶果酱放进后面的篮子，不对，放红色盒子", S(1, [12], 16))
E(1, P, "location:superlative", "最左边的牛角包放进前面的篮子", S(1, [9], 13), chk=("lr", "牛角包", {}, 1))
E(1, P, "question:count inside", "前面的篮子里面有多少粒餐包？", N(1))
E(1, P, "inside", "那块白色的芝士放进后面那个篮子", S(1, [7], 14))
E(1, P, "plain codeswitch", "那条法棍放进 box 啦", S(1, [11], 16))
E(1, P, "question:where inside", "餐包都在哪里？", W([1, 2, 3, 4, 19]))
E(1, P, "location:row location:superlative", "第二排最右边那个，放进托盘", S(1, [8], 15),
  chk=("lr", None, {"row": 2}, -1))

# ---- d2
E(2, P, "echo-replace inside", "把那粒绿色的餐包放进托盘", S(1, [2], 15), obj="没有绿色的？酱拿棕色那粒啦")
E(2, P, "choice location:superlative", "那粒白色的餐包放进盒子", S(1, [4], 16),
  chk=("lr", "餐包", {"color": "白色"}, -1), obj="最右边那粒", name="最右边那粒白餐包")
E(2, P, "quantity", "五个牛角包放去后面的篮子", S(2, [9, 10], 14), qty="两个罢了")
E(2, P, "size inside", "那块大的白芝士放进盒子", S(1, [7], 16), obj="小的那块，白色的")
E(2, P, "echo-replace", "那条法棍放进碗里", S(1, [11], 16), des="没有碗？那放去盒子 lor")
E(2, P, "choice", "那瓶果酱放进篮子", S(1, [12], 14), des="后面那个")
E(2, P, "echo-replace codeswitch inside", "那个 donut 放去托盘", S(1, [8], 15),
  obj="没有 donut 哦？酱拿贝果啦")
E(2, P, "correction", "那个贝果放进黄色的盒子", S(1, [8], 16), des="讲错，红色的盒子")
E(2, P, "location:middle choice", "中间的牛角包放去托盘", S(1, [9], 15),
  chk=("lr", "牛角包", {}, 1), obj="左边那个", name="左边的牛角包")
E(2, P, "choice size", "那块小芝士放进前面的篮子", S(1, [6], 13), obj="黄色那块", name="黄色的小芝士")
E(2, P, "question:count", "白色的牛角包有几个？", N(0))
E(2, P, "question:where correction", "那瓶蓝色的果酱在哪里？", W([12]), obj="哦，是红色的果酱")
E(2, P, "quantity", "三条法棍放进托盘", S(1, [11], 15), qty="一条罢了")
E(2, P, "choice fragment:obj size", "黄色那个放进盒子", S(1, [5], 16), obj="黄色的大芝士", name="大块的芝士")
E(2, P, "correction", "那个棕色的牛角包放进后面的篮子", S(1, [9], 14),
  chk=("lr", "牛角包", {}, 1), obj="不是啦，黄色的，左边那个")
E(2, P, "quantity choice", "两条法棍放进篮子", S(1, [11], 13), qty="一条罢了，只有一条",
  des="前面那个")
E(2, P, "choice", "那个黄色的芝士放进绿色篮子", S(1, [5], 14), obj="大块那个", name="大块的黄芝士",
  des="棕色的，后面那个")

# ---- d3
E(3, P, "plain quantity", "我要白色的餐包", S(2, [1, 3, 4], 16), qty="两粒", des="红色的盒子")
E(3, P, "fragment:obj", "那条法棍", S(1, [11], 14), des="放去后面的篮子")
E(3, P, "quantity", "牛角包放进托盘", S(2, [9, 10], 15), qty="两个都要")
E(3, P, "fragment:obj", "红色的那个，放进篮子，前面的", S(1, [12], 13), obj="红色的果酱", name="果酱")
E(3, P, "fragment:des inside", "贝果拿走", S(1, [8], 13), qty="一个罢了", des="前面的篮子")
E(3, P, "location:row quantity inside", "前面那排的餐包", S(4, [1, 2, 3, 4], 15), qty="全部四粒",
  des="托盘")
E(3, P, "polite size", "那块大芝士，麻烦帮我拿一下", S(1, [5], 16), des="红盒子")
E(3, P, "fragment:obj inside", "棕色的餐包", S(1, [2], 14), qty="一粒罢了", des="后面的篮子")
E(3, P, "location:ordinal", "从左边数第二块芝士", S(1, [6], 15), chk=("lr", "芝士", {}, 2),
  qty="一块", des="托盘")
E(3, P, "location:row quantity", "黄色的东西，第二排的", S(2, [5, 6], 13), qty="全部，两块", name="芝士",
  des="前面的篮子")
E(3, P, "location:superlative codeswitch", "最右边那粒餐包", S(1, [4], 16), chk=("lr", "餐包", {}, -1),
  des="box lah")
E(3, P, "conjunction", "法棍和贝果", S(2, [8, 11], 14), qty="各一个", des="后面的篮子")
E(3, P, "size inside", "小的白芝士", S(1, [7], 13), qty="一块", des="前面那个篮子")
E(3, P, "fragment:obj quantity", "芝士，黄色的", S(2, [5, 6], 15), qty="两块都要", des="托盘")

# ---- d4
E(4, P, "echo-replace quantity", "我要紫色的餐包", S(3, [1, 3, 4], 14), obj="没有紫色的哦？那白色的咯",
  qty="三粒全部", des="后面的篮子")
E(4, P, "choice location:middle", "那粒白色的餐包", S(1, [3], 15), chk=("mid", "餐包", {"color": "白色"}),
  obj="中间那粒", name="中间那粒白餐包", des="托盘")
E(4, P, "quantity", "六个牛角包", S(2, [9, 10], 16), qty="两个罢了", des="红色的盒子")
E(4, P, "echo-replace quantity", "牛角包放进碗", S(2, [9, 10], 15), qty="两个",
  des="没有碗？酱放托盘啦")
E(4, P, "choice size", "那块小芝士", S(1, [7], 14), obj="白色那块", name="白色的小芝士",
  des="后面的篮子")
E(4, P, "location:middle choice", "中间的牛角包", S(1, [10], 16), chk=("lr", "牛角包", {}, -1),
  obj="右边那个", name="右边的牛角包", des="盒子")
E(4, P, "correction", "黑色的法棍", S(1, [11], 13), obj="讲错了，棕色的法棍", qty="一条",
  des="前面的篮子")
E(4, P, "choice fragment:obj", "棕色的那个", S(1, [8], 15), obj="棕色的贝果", name="贝果",
  qty="一个", des="托盘")
E(4, P, "choice", "果酱放去篮子", S(1, [12], 14), qty="一瓶", des="后面那个")
E(4, P, "quantity", "两瓶果酱", S(1, [12], 15), qty="一瓶罢了", des="托盘")
E(4, P, "echo-replace inside", "绿色的芝士", S(1, [7], 16), obj="没有绿色？酱拿白色那块", qty="一块",
  des="盒子")
E(4, P, "quantity", "三块黄色的芝士", S(2, [5, 6], 13), qty="两块罢了", des="前面的篮子")

# ---- Chinese on the English-valued maps (code-switching; tagged en-values)
M = "minibar_trolley"
E(1, M, "en-values codeswitch", "帮我拿那瓶 white wine 放进 bin", S(1, [12], 18))
E(1, M, "en-values codeswitch quantity:both", "两包 cracker 都放进前面的 basket", S(2, [13, 14], 16))
E(1, M, "en-values codeswitch question:what inside", "红色的 box 里面有什么？", W([19, 20]))
E(1, M, "en-values location:superlative", "最左边那罐汽水放去后面的篮子", S(1, [1], 17),
  chk=("lr", "soda", {}, 1))
E(2, M, "en-values codeswitch choice location:middle", "那罐红色的 soda 放去 bin", S(1, [2], 18),
  chk=("mid", "soda", {"color": "red"}), obj="红色的，中间那罐")
E(2, M, "en-values choice size", "那瓶大的啤酒放进黑色的篮子", S(1, [6], 16), des="前面那个")
E(2, M, "en-values codeswitch echo-replace", "那瓶 orange juice 放进 box", S(1, [11], 15),
  obj="没有 juice 哦？酱拿那瓶 red wine")
E(3, M, "en-values quantity inside codeswitch", "巧克力", S(2, [9, 10], 17), qty="两块都要",
  des="后面的 basket")
E(3, M, "en-values fragment:obj codeswitch", "那瓶绿色的啤酒", S(1, [8], 18), des="放 bin 啦")
E(3, M, "en-values location:row codeswitch", "前面那排的 soda", S(5, [1, 2, 3, 4, 5], 15),
  qty="全部五罐", des="红色 box")
E(4, M, "en-values quantity inside", "三块巧克力", S(2, [9, 10], 16), qty="两块罢了", des="前面的篮子")
E(4, M, "en-values choice inside codeswitch", "那罐 soda", S(1, [5], 17), obj="绿色那罐",
  name="绿色的 soda", des="后面的篮子")

B = "sample_bench"
E(1, B, "en-values", "那个红色的塞子放进 tray", S(1, [2], 15))
E(1, B, "en-values codeswitch quantity:all inside", "黑色的 stopper 全部放进黄色的 bin", S(3, [1, 3, 4], 16))
E(1, B, "en-values codeswitch question:what inside", "tray 上面有什么东西？", W([17, 18]))
E(1, B, "en-values codeswitch size", "大的那个 crucible 放去左边的 box", S(1, [5], 13))
E(2, B, "en-values codeswitch choice", "那个 pestle 放进白色的 box", S(1, [8], 14), des="右边那个")
E(2, B, "en-values codeswitch echo-replace inside", "那个绿色的 cassette 放进 tray", S(1, [10], 15),
  obj="没有绿色的？拿粉红色那个咯")
E(2, B, "en-values codeswitch quantity", "四个蓝色的 cassette 放进 bin", S(2, [9, 11], 16),
  qty="两个罢了")
E(3, B, "en-values codeswitch size quantity", "小的 crucible", S(2, [6, 7], 14), qty="两个都要",
  des="右边的 box")
E(3, B, "en-values codeswitch fragment:obj", "那支 stirrer", S(1, [12], 15), des="放 tray 啦")
E(3, B, "en-values location:ordinal codeswitch", "从左边数第二个塞子", S(1, [2], 13),
  chk=("lr", "stopper", {}, 2), qty="一个", des="左边的 box")
E(4, B, "en-values codeswitch choice location:superlative", "那个黑色的 stopper", S(1, [1], 14),
  chk=("lr", "stopper", {"color": "black"}, 1), obj="最左边那个", des="右边的 box")
E(4, B, "en-values codeswitch correction", "灰色的 pestle", S(1, [8], 16), obj="不是啦，白色的 pestle",
  qty="一个", des="bin")

C = "cheese_stall"
E(1, C, "en-values codeswitch", "那个黄色的 gouda 放进 tray", S(1, [2], 12))
E(1, C, "en-values codeswitch quantity:both", "两个 sourdough 都放去左边的 basket", S(2, [9, 11], 14))
E(1, C, "en-values codeswitch question:count", "有几多个 brie？", N(2))
E(1, C, "en-values codeswitch quantity:all polysemy:orange", "橙色的 cheddar 全部放进绿色的 box",
  S(2, [5, 6], 13))
E(2, C, "en-values codeswitch choice location:superlative", "那个红色的 gouda 放进 box", S(1, [3], 13),
  chk=("lr", "gouda", {"color": "red"}, -1), obj="右边那个", name="右边那个红色的 gouda")
E(2, C, "en-values codeswitch choice", "那块 focaccia 放进黄色的 basket", S(1, [10], 14), des="左边那个")
E(2, C, "en-values codeswitch size inside", "那块大的白色 cheddar 放去 tray", S(1, [7], 12),
  obj="小的那块啦，白色的")
E(3, C, "en-values codeswitch quantity fragment:obj", "brie", S(2, [4, 8], 15), qty="两个都要",
  des="右边的 basket")
E(3, C, "en-values codeswitch fragment:obj", "那块 focaccia", S(1, [10], 13), des="放去 box 啦")
E(3, C, "en-values codeswitch location:row inside", "前面那排的 gouda", S(3, [1, 2, 3], 14),
  qty="全部三个", des="左边的 basket")
E(4, C, "en-values codeswitch choice location:superlative", "那个 sourdough", S(1, [9], 12),
  chk=("lr", "sourdough", {}, 1), obj="左边那个", des="tray")
E(4, C, "en-values codeswitch echo-replace", "绿色的 gouda", S(1, [2], 15), obj="没有绿色？酱拿黄色那个",
  qty="一个", des="右边的 basket")
