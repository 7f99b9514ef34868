# Chinese episodes of blind set 40, typed by hand, written on their own (not translated) in
# Hangzhou/Zhejiang-flavoured Mandarin: 个 as the particle 的 (红个, 大个, 左边个), 伐, 物事, 晓得, 蛮,
# 拨 (= 把/给), 搭 (= 和), 摆 (= 放), 格么, 啥西, 葛只, 木佬佬, 前头/后头/里头, 嘞.
# E(dataset, scene, say, answers, expect, kind, chk)
from common import E, A, sort, cnt, objs, rank, middle

J, Z = 'zh_jiuba', 'zh_zhuoyou'
B, P, K = 'bar_counter', 'parcel_counter', 'bike_stand'

# ---------------------------------------------------------------- zh_jiuba, dataset 1
E(1, J, "蛮大个那只开瓶器，拨我摆到碗里去。",
  A(o="大个那只开瓶器，银色个", d="白个碗", q="一只"),
  sort(1, [6], 18), "size dialect:ge dialect:bo dialect:man")
E(1, J, "台子上吸管一共几根啊？",
  A(loc="台子上个，托盘里个不算", o="吸管"),
  cnt(5), "question:count inside")
E(1, J, "左边个托盘里有啥西物事伐？",
  A(loc="左边那只托盘", d="左边那只托盘"),
  objs([]), "question:what dialect:ge dialect:wushi dialect:fa")
E(1, J, "樱桃就一只，摆到右边个托盘里。",
  A(o="台子上那只樱桃", d="右边那只托盘", q="一只"),
  sort(1, [12], 17), "plain inside dialect:ge",
  chk=lambda s: {'to': rank(s.conts('托盘'), 'right')})
E(1, J, "中间那根吸管拨我摆到桶里。",
  A(o="中间那根，白个", d="桶", q="一根"),
  sort(1, [3], 15), "location:middle dialect:bo",
  chk=lambda s: middle(s.loose('吸管')))
E(1, J, "红个吸管当中，中间那根摆到空个托盘里。",
  A(o="红个里头中间那根", d="空个那只托盘，左边个", q="一根"),
  sort(1, [2], 16), "location:middle container:state dialect:ge",
  chk=lambda s: middle(s.loose('吸管', '红色')))
E(1, J, "量酒器搭薄荷，两样都摆到碗里。",
  A(o="量酒器搭薄荷", d="白个碗", q="两样，一样一只"),
  sort(2, [9, 13], 18), "conjunction dialect:da")
E(1, J, "右边数过来第二根吸管，摆到冰桶里。",
  A(o="右边数第二根，红个", d="冰桶，右前头那只", q="一根"),
  sort(1, [4], 15), "location:ordinal synonym:冰桶",
  chk=lambda s: rank(s.loose('吸管'), 'right', 2))
E(1, J, "离你最近个吸管摆到左边个托盘里。",
  A(o="最近那根，白个", d="左边个托盘", q="一根"),
  sort(1, [3], 16), "location:superlative dialect:ge",
  chk=lambda s: rank(s.loose('吸管'), 'near'))
E(1, J, "薄荷摆在啥地方？",
  A(o="薄荷", loc="台子上"),
  objs([13]), "question:where dialect:where")
E(1, J, "碗里有几样物事？",
  A(loc="白个碗", d="白个碗"),
  cnt(2), "question:count inside dialect:wushi")
E(1, J, "红个吸管统统摆到右边个托盘里。",
  A(q="统统，三根", o="台子上红个吸管", d="右边个托盘"),
  sort(3, [1, 2, 4], 17), "quantity:all dialect:ge")
E(1, J, "两只青柠都拨我摆到桶里去。",
  A(q="两只都要，蛮好", o="台子上两只青柠", d="桶"),
  sort(2, [10, 11], 15), "quantity:both inside dialect:bo")
E(1, J, "小个黑开瓶器摆到左边托盘里。",
  A(o="小个黑个开瓶器", d="左边托盘", q="一只"),
  sort(1, [8], 16), "size dialect:ge")
E(1, J, "除了白个，吸管统统摆到左边个托盘里。",
  A(q="三根，红个", o="红个吸管", d="左边个托盘"),
  sort(3, [1, 2, 4], 16), "exclusion quantity:all dialect:ge")
E(1, J, "随便拿一只开瓶器，摆到碗里。",
  A(o="随便哪只", d="碗", q="一只"),
  sort(1, [6, 7, 8], 18), "quantity")
E(1, J, "第二排最右边个物事摆到右边托盘里。",
  A(o="量酒器", d="右边个托盘", q="一只"),
  sort(1, [9], 17), "location:row location:superlative dialect:wushi dialect:ge",
  chk=lambda s: rank(s.loose(row=0.450), 'right'))
E(1, J, "橙色个搅拌棒摆到桶里，好伐？",
  A(o="搅拌棒，橙色个", d="桶", q="一根"),
  sort(1, [14], 15), "polysemy:orange dialect:fa dialect:ge")
E(1, J, "桶里头是啥西物事？",
  A(loc="桶里", d="桶"),
  objs([19]), "question:what inside dialect:wushi")
E(1, J, "左边个青柠摆到碗里。",
  A(o="左边那只青柠，台子上个", d="白个碗", q="一只"),
  sort(1, [10], 18), "location:superlative inside dialect:ge",
  chk=lambda s: rank(s.loose('青柠'), 'left'))
E(1, J, "空个托盘晓得伐？量酒器摆到那里去。",
  A(o="量酒器", d="空个那只托盘，左边个", q="一只"),
  sort(1, [9], 16), "container:state dialect:xiaode dialect:fa dialect:ge")

# ---------------------------------------------------------------- zh_jiuba, dataset 2
E(2, J, "四根红吸管摆到桶里。",
  A(q="只有三根啊？格么三根", o="红个吸管", d="桶"),
  sort(3, [1, 2, 4], 15), "quantity")
E(2, J, "小个开瓶器摆到碗里。",
  A(o="银色个那只", Obj_location="左边那只，银色个", d="碗", q="一只，银色个那只"),
  sort(1, [7], 18), "choice size dialect:ge")
E(2, J, "柠檬摆到桶里去。",
  A(o="没柠檬啊？格么拿左边那只青柠", d="桶", q="一只，左边那只青柠"),
  sort(1, [10], 15), "echo-replace choice",
  chk=lambda s: rank(s.loose('青柠'), 'left'))
E(2, J, "橙子拨我摆到右边托盘里。",
  A(o="没橙子啊？格么橙色个搅拌棒", d="右边个托盘", q="一根搅拌棒"),
  sort(1, [14], 17), "echo-replace polysemy:orange dialect:bo")
E(2, J, "樱桃摆到托盘里。",
  A(o="台子上那只樱桃", d="左边那只", q="一只"),
  sort(1, [12], 16), "choice:des fragment:des inside",
  chk=lambda s: {'to': rank(s.conts('托盘'), 'left')})
E(2, J, "那根白个吸管摆到左边托盘里。",
  A(o="最右边那根", d="左边托盘", q="一根，最右边那根"),
  sort(1, [5], 16), "choice location:superlative dialect:ge",
  chk=lambda s: rank(s.loose('吸管', '白色'), 'right'))
E(2, J, "那只银色个开瓶器摆到桶里。",
  A(o="大个那只", d="桶", q="一只，大个那只"),
  sort(1, [6], 15), "choice size dialect:ge")
E(2, J, "薄荷摆到红个碗里。",
  A(o="薄荷", d="说错嘞，是白个碗", q="就葛一样"),
  sort(1, [13], 18), "correction dialect:ge")
E(2, J, "黑个量酒器摆到右边托盘里。",
  A(o="银色个啊？格么就是那只量酒器", d="右边托盘", q="一只"),
  sort(1, [9], 17), "echo-replace dialect:ge")
E(2, J, "中间那根白吸管摆到桶里。",
  A(o="就两根啊？格么左边那根", d="桶", q="一根，左边那根"),
  sort(1, [3], 15), "location:middle choice",
  chk=lambda s: rank(s.loose('吸管', '白色'), 'left'))
E(2, J, "桶里有几只樱桃？",
  A(loc="桶里", d="桶"),
  cnt(0), "question:count inside")
E(2, J, "那只青柠摆到篮子里。",
  A(o="右边那只", d="没篮子啊？格么右边个托盘", q="一只，右边那只"),
  sort(1, [11], 17), "echo-replace choice",
  chk=lambda s: rank(s.loose('青柠'), 'right'))
E(2, J, "黄个搅拌棒在啥地方？",
  A(o="不是黄个，橙色个搅拌棒", loc="台子上"),
  objs([14]), "question:where correction dialect:ge")
E(2, J, "大个黑开瓶器摆到碗里。",
  A(o="噢，黑个是小个，就是小个黑开瓶器", d="碗", q="一只"),
  sort(1, [8], 18), "correction size dialect:ge")
E(2, J, "三只青柠摆到左边托盘里。",
  A(q="台子上就两只？格么两只", o="台子上个青柠", d="左边托盘"),
  sort(2, [10, 11], 16), "quantity inside")
E(2, J, "左边数过去第三根吸管摆到后头个托盘里。",
  A(o="左边数第三根，白个", d="右边那只", q="一根"),
  sort(1, [3], 17), "location:ordinal choice:des fragment:des dialect:ge",
  chk=lambda s: rank(s.loose('吸管'), 'left', 3))
E(2, J, "搅拌棒摆到盒子里。",
  A(o="搅拌棒", d="没盒子啊？格么摆到桶里", q="一根"),
  sort(1, [14], 15), "echo-replace")
E(2, J, "托盘里有啥西？",
  A(loc="右边那只托盘", d="右边那只托盘"),
  objs([22]), "question:what choice:des inside")

# ---------------------------------------------------------------- zh_jiuba, dataset 3
E(3, J, "红个吸管。",
  A(q="统统要，三根", d="右边个托盘", o="台子上红个吸管"),
  sort(3, [1, 2, 4], 17), "quantity fragment:obj dialect:ge")
E(3, J, "大个开瓶器拨我收起来。",
  A(d="左边个托盘", o="大个开瓶器", q="一只"),
  sort(1, [6], 16), "size dialect:bo dialect:ge")
E(3, J, "摆到碗里去。",
  A(o="量酒器", q="一只量酒器", d="碗"),
  sort(1, [9], 18), "fragment:obj")
E(3, J, "里头有啥西物事？",
  A(loc="白个碗里", d="白个碗"),
  objs([20, 21]), "question:what inside dialect:wushi")
E(3, J, "青柠摆到桶里。",
  A(q="两只都要", o="台子上个青柠", d="桶"),
  sort(2, [10, 11], 15), "quantity inside")
E(3, J, "有几根啊？",
  A(o="白个吸管，台子上个", loc="台子上白个吸管"),
  cnt(2), "question:count fragment:obj inside")
E(3, J, "薄荷。",
  A(d="左边个托盘", q="就一样", o="薄荷"),
  sort(1, [13], 16), "fragment:obj")
E(3, J, "吸管要两根。",
  A(d="右边个托盘", o="随便哪两根，颜色无所谓", q="两根"),
  sort(2, [1, 2, 3, 4, 5], 17), "quantity")
E(3, J, "最右边个吸管。",
  A(d="冰桶", o="最右边那根，白个", q="一根"),
  sort(1, [5], 15), "location:superlative synonym:冰桶 dialect:ge",
  chk=lambda s: rank(s.loose('吸管'), 'right'))
E(3, J, "小个黑开瓶器拨我弄好。",
  A(d="右边个托盘", o="小个黑个", q="一只"),
  sort(1, [8], 17), "size dialect:bo dialect:ge")
E(3, J, "那只樱桃摆过去。",
  A(d="摆到桶里", o="台子上那只樱桃", q="一只"),
  sort(1, [12], 15), "inside")
E(3, J, "开瓶器来一只。",
  A(d="左边个托盘", o="随便哪只", q="一只"),
  sort(1, [6, 7, 8], 16), "quantity")
E(3, J, "搅拌棒摆到……",
  A(d="白个碗里", o="搅拌棒", q="一根"),
  sort(1, [14], 18), "fragment:des")

# ---------------------------------------------------------------- zh_jiuba, dataset 4
E(4, J, "五只青柠。",
  A(q="就两只啊？格么两只", d="碗里", o="台子上个青柠"),
  sort(2, [10, 11], 18), "quantity inside")
E(4, J, "小个开瓶器。",
  A(o="黑个那只", d="桶", q="一只，黑个那只"),
  sort(1, [8], 15), "choice size dialect:ge")
E(4, J, "吸管摆到托盘里。",
  A(q="两根，白个", o="白个，台子上两根", d="左边个托盘"),
  sort(2, [3, 5], 16), "quantity choice:des inside")
E(4, J, "紫色个吸管。",
  A(o="不是紫个，红个；最左边那根", d="右边托盘", q="一根，最左边红个"),
  sort(1, [1], 17), "correction location:superlative dialect:ge",
  chk=lambda s: rank(s.loose('吸管', '红色'), 'left'))
E(4, J, "冰块摆到桶里。",
  A(o="没冰块啊？格么薄荷", d="桶", q="一样，薄荷"),
  sort(1, [13], 15), "echo-replace")
E(4, J, "黄个物事在啥地方？",
  A(o="说错嘞，橙色个那根搅拌棒", loc="台子上"),
  objs([14]), "question:where correction dialect:wushi dialect:ge")
E(4, J, "两只樱桃。",
  A(q="台子上就一只？格么一只", d="左边托盘", o="台子上个樱桃"),
  sort(1, [12], 16), "quantity inside")
E(4, J, "拨我摆到托盘里。",
  A(o="量酒器", q="一只量酒器", d="右边那只"),
  sort(1, [9], 17), "fragment:obj choice:des dialect:bo")
E(4, J, "中间那只青柠。",
  A(o="两只啊？格么右边那只", d="碗", q="一只，右边那只"),
  sort(1, [11], 18), "location:middle choice inside",
  chk=lambda s: rank(s.loose('青柠'), 'right'))
E(4, J, "银色个搅拌棒。",
  A(o="不是银色个，橙色个搅拌棒", d="左边托盘", q="一根"),
  sort(1, [14], 16), "correction dialect:ge")
E(4, J, "开瓶器摆到篮子里。",
  A(o="小个银色个那只", q="一只，小个银色个", d="没篮子？格么碗里"),
  sort(1, [7], 18), "echo-replace choice size")

# ---------------------------------------------------------------- zh_zhuoyou, dataset 1
E(1, Z, "大个卡牌摆到盒子里。",
  A(o="大个红卡牌", d="棕色个盒子", q="一张"),
  sort(1, [5], 16), "size dialect:ge")
E(1, Z, "桌子上骨牌有几块？",
  A(loc="桌子上", o="骨牌"),
  cnt(4), "question:count inside")
E(1, Z, "后头那只碗里有啥西物事？",
  A(loc="后头那只碗", d="后头那只碗"),
  objs([19, 20]), "question:what inside dialect:wushi")
E(1, Z, "麻烦你嘞，计时器摆到托盘里。",
  A(o="白个计时器", d="白个托盘", q="一只"),
  sort(1, [8], 17), "plain polite")
E(1, Z, "黄个代币当中那只，摆到前头个碗里。",
  A(o="黄个当中那只", d="前头那只碗", q="一只"),
  sort(1, [10], 14), "location:middle dialect:ge",
  chk=lambda s: {'from': [middle(s.loose('代币', '黄色'))], 'to': rank(s.conts('碗'), 'front')})
E(1, Z, "左边数过来第三只代币摆到盒子里。",
  A(o="左边数第三只，绿个", d="盒子", q="一只"),
  sort(1, [11], 16), "location:ordinal",
  chk=lambda s: rank(s.loose('代币'), 'left', 3))
E(1, Z, "两块黑骨牌都摆到托盘里。",
  A(q="两块都要", o="黑个骨牌", d="托盘"),
  sort(2, [2, 4], 17), "quantity:both")
E(1, Z, "离你最近个骨牌摆到后头个碗里。",
  A(o="最近那块，白个", d="后头那只碗", q="一块"),
  sort(1, [3], 15), "location:superlative dialect:ge",
  chk=lambda s: {'from': [rank(s.loose('骨牌'), 'near')], 'to': rank(s.conts('碗'), 'back')})
E(1, Z, "计分板摆在啥地方？晓得伐？",
  A(o="计分板", loc="桌子上"),
  objs([13]), "question:where dialect:xiaode dialect:fa dialect:where")
E(1, Z, "托盘里有几张卡牌？",
  A(loc="白个托盘", d="白个托盘"),
  cnt(1), "question:count inside")
E(1, Z, "黄个代币统统摆到盒子里。",
  A(q="统统，三只", o="桌子上黄个代币", d="盒子"),
  sort(3, [9, 10, 12], 16), "quantity:all inside dialect:ge")
E(1, Z, "小个蓝卡牌搭计时器，摆到前头个碗里。",
  A(o="小个蓝卡牌搭计时器", d="前头那只碗", q="两样"),
  sort(2, [7, 8], 14), "conjunction size dialect:da dialect:ge")
E(1, Z, "右边那块黑骨牌摆到盒子里。",
  A(o="右边那块黑个", d="盒子", q="一块"),
  sort(1, [4], 16), "location:comparative",
  chk=lambda s: rank(s.loose('骨牌', '黑色'), 'right'))
E(1, Z, "除了绿个，代币统统摆到后头个碗里。",
  A(q="三只，黄个", o="黄个代币", d="后头那只碗"),
  sort(3, [9, 10, 12], 15), "exclusion quantity:all inside dialect:ge")
E(1, Z, "红卡牌随便拿一张，摆到托盘里。",
  A(o="随便哪张", d="托盘", q="一张"),
  sort(1, [5, 6], 17), "quantity inside")
E(1, Z, "第三排最右边个物事摆到托盘里。",
  A(o="计分板", d="托盘", q="一块"),
  sort(1, [13], 17), "location:row location:superlative dialect:wushi dialect:ge",
  chk=lambda s: rank(s.loose(row=0.600), 'right'))
E(1, Z, "前头那只碗里有几样物事？",
  A(loc="前头那只碗", d="前头那只碗"),
  cnt(1), "question:count inside dialect:wushi")
E(1, Z, "左边那块白骨牌摆到盒子里，好伐？",
  A(o="左边那块白个", d="盒子", q="一块"),
  sort(1, [1], 16), "location:comparative dialect:fa",
  chk=lambda s: rank(s.loose('骨牌', '白色'), 'left'))
E(1, Z, "第二排当中那张卡牌拨我摆到托盘里。",
  A(o="当中那张，小个红个", d="托盘", q="一张"),
  sort(1, [6], 17), "location:middle location:row dialect:bo",
  chk=lambda s: middle(s.loose('卡牌')))
E(1, Z, "骨牌木佬佬，白个两块摆到前头个碗里。",
  A(q="两块", o="桌子上白个骨牌", d="前头那只碗"),
  sort(2, [1, 3], 14), "quantity inside dialect:mulaolao dialect:ge")

# ---------------------------------------------------------------- zh_zhuoyou, dataset 2
E(2, Z, "五只黄代币摆到盒子里。",
  A(q="桌子上就三只？格么三只", o="桌子上黄个代币", d="盒子"),
  sort(3, [9, 10, 12], 16), "quantity inside")
E(2, Z, "那张小个卡牌摆到托盘里。",
  A(o="蓝个那张", d="托盘", q="一张，蓝个"),
  sort(1, [7], 17), "choice size dialect:ge")
E(2, Z, "骨牌拿一块摆到蓝色个碗里。",
  A(o="随便哪块", d="前头那只", q="一块"),
  sort(1, [1, 2, 3, 4], 14), "quantity choice:des fragment:des dialect:ge",
  chk=lambda s: {'to': rank(s.conts('碗'), 'front')})
E(2, Z, "骰子摆到盒子里。",
  A(o="没骰子啊？格么拿计时器", d="盒子", q="一只计时器"),
  sort(1, [8], 16), "echo-replace")
E(2, Z, "绿个卡牌摆到托盘里。",
  A(o="说错嘞，蓝个卡牌", d="托盘", q="一张，蓝个"),
  sort(1, [7], 17), "correction dialect:ge")
E(2, Z, "中间那块骨牌摆到盒子里。",
  A(o="四块啊？格么左边数第二块", d="盒子", q="一块，左边数第二块"),
  sort(1, [2], 16), "location:middle choice location:ordinal",
  chk=lambda s: rank(s.loose('骨牌'), 'left', 2))
E(2, Z, "计时器摆到篮子里。",
  A(o="计时器", d="没篮子？格么盒子里", q="一只"),
  sort(1, [8], 16), "echo-replace")
E(2, Z, "那块白骨牌摆到碗里。",
  A(o="右边那块", d="后头那只", q="一块，右边那块"),
  sort(1, [3], 15), "choice choice:des",
  chk=lambda s: {'from': [rank(s.loose('骨牌', '白色'), 'right')], 'to': rank(s.conts('碗'), 'back')})
E(2, Z, "黑个计分板在啥地方？",
  A(o="不是黑个，棕色个计分板", loc="桌子上"),
  objs([13]), "question:where correction dialect:ge")
E(2, Z, "盒子里有几只代币？",
  A(loc="盒子里", d="盒子"),
  cnt(0), "question:count")
E(2, Z, "大个蓝卡牌摆到盒子里。",
  A(o="噢，蓝个是小个，就葛张", d="盒子", q="一张"),
  sort(1, [7], 16), "correction size dialect:ge")
E(2, Z, "三只黄代币摆到红个盒子里。",
  A(q="三只", o="黄个代币，桌子上个", d="不是红个，棕色个盒子"),
  sort(3, [9, 10, 12], 16), "correction inside dialect:ge")
E(2, Z, "三张红卡牌摆到后头那只碗里。",
  A(q="桌子上两张啊？格么两张", o="桌子上个红卡牌", d="后头那只碗"),
  sort(2, [5, 6], 15), "quantity inside")
E(2, Z, "中间那只碗里有啥西？",
  A(loc="前头那只", d="前头那只碗"),
  objs([18]), "question:what location:middle choice:des inside")
E(2, Z, "黄个计时器摆到盒子里。",
  A(o="白个啊？就是葛只计时器", d="盒子", q="一只"),
  sort(1, [8], 16), "echo-replace dialect:ge")
E(2, Z, "代币摆到桶里，统统。",
  A(d="没桶啊？格么托盘里", q="统统，四只", o="桌子上个代币"),
  sort(4, [9, 10, 11, 12], 17), "echo-replace quantity:all inside")

# ---------------------------------------------------------------- zh_zhuoyou, dataset 3
E(3, Z, "黑骨牌。",
  A(q="两块都要", d="盒子", o="黑个骨牌"),
  sort(2, [2, 4], 16), "quantity fragment:obj")
E(3, Z, "计分板收起来。",
  A(d="托盘里", o="计分板", q="一块"),
  sort(1, [13], 17), "plain")
E(3, Z, "摆到前头那只碗里。",
  A(o="小个红卡牌", q="一张小个红卡牌", d="前头那只碗"),
  sort(1, [6], 14), "fragment:obj inside")
E(3, Z, "里头有几样？",
  A(loc="后头那只碗", d="后头那只碗"),
  cnt(2), "question:count inside")
E(3, Z, "代币要两只。",
  A(d="后头那只碗", o="随便哪两只", q="两只"),
  sort(2, [9, 10, 11, 12], 15), "quantity")
E(3, Z, "蛮大个那张卡牌拨我弄好。",
  A(d="盒子里", o="大个卡牌，红个", q="一张"),
  sort(1, [5], 16), "size dialect:bo dialect:ge dialect:man")
E(3, Z, "最右边那只代币。",
  A(d="托盘", o="最右边那只，黄个", q="一只"),
  sort(1, [12], 17), "location:superlative fragment:obj",
  chk=lambda s: rank(s.loose('代币'), 'right'))
E(3, Z, "绿个代币。",
  A(d="盒子", q="一只", o="桌子上那只绿个"),
  sort(1, [11], 16), "inside dialect:ge")
E(3, Z, "卡牌。",
  A(q="统统", o="桌子上个卡牌", d="托盘"),
  sort(3, [5, 6, 7], 17), "quantity:all fragment:obj inside")
E(3, Z, "计时器搭计分板。",
  A(d="统统摆到盒子里", q="两样", o="计时器搭计分板"),
  sort(2, [8, 13], 16), "conjunction dialect:da")
E(3, Z, "右边数过来第二块骨牌。",
  A(d="前头那只碗", o="右边数第二块，白个", q="一块"),
  sort(1, [3], 14), "location:ordinal",
  chk=lambda s: rank(s.loose('骨牌'), 'right', 2))
E(3, Z, "白个骨牌统统。",
  A(d="托盘", q="统统，两块", o="桌子上白个骨牌"),
  sort(2, [1, 3], 17), "quantity:all inside dialect:ge")

# ---------------------------------------------------------------- zh_zhuoyou, dataset 4
E(4, Z, "六只代币。",
  A(q="桌子上就四只？格么四只", d="盒子", o="桌子上个代币"),
  sort(4, [9, 10, 11, 12], 16), "quantity inside")
E(4, Z, "红个卡牌摆到碗里。",
  A(q="两张都要", d="后头那只", o="桌子上红个卡牌"),
  sort(2, [5, 6], 15), "quantity choice:des inside dialect:ge")
E(4, Z, "棋子收起来。",
  A(o="没棋子啊？格么黑个骨牌", q="两块黑个", d="托盘"),
  sort(2, [2, 4], 17), "echo-replace quantity")
E(4, Z, "小个卡牌。",
  A(o="红个那张", d="托盘", q="一张，红个"),
  sort(1, [6], 17), "choice size inside dialect:ge")
E(4, Z, "紫色个物事在啥地方？",
  A(o="说错嘞，是蓝个卡牌", loc="桌子上"),
  objs([7]), "question:where correction dialect:wushi dialect:ge")
E(4, Z, "中间那只代币。",
  A(o="四只啊？格么绿个那只", d="前头那只碗", q="一只，绿个"),
  sort(1, [11], 14), "location:middle choice")
E(4, Z, "摆到碗里。",
  A(o="计时器", q="一只计时器", d="后头那只"),
  sort(1, [8], 15), "fragment:obj choice:des")
E(4, Z, "三块白骨牌。",
  A(q="就两块？格么两块", d="盒子", o="桌子上白个骨牌"),
  sort(2, [1, 3], 16), "quantity inside")
E(4, Z, "黄个计分板。",
  A(o="不是黄个，棕色个计分板", d="托盘", q="一块"),
  sort(1, [13], 17), "correction dialect:ge")
E(4, Z, "蓝个代币。",
  A(o="不是蓝个，绿个代币", d="前头那只碗", q="一只"),
  sort(1, [11], 14), "correction dialect:ge")
E(4, Z, "骨牌摆到红个碗里。",
  A(q="一块，最左边那块", o="最左边那块白个", d="不是红个，蓝个，后头那只"),
  sort(1, [1], 15), "correction choice:des location:superlative dialect:ge",
  chk=lambda s: rank(s.loose('骨牌'), 'left'))

# ---------------------------------------------------------------- English-valued maps
# bar_counter: 橄榄 olive, 量酒器 jigger, 樱桃 cherry, 薄荷 mint, 开瓶器 corkscrew, 杯垫 coaster, 橙子 orange
E(1, B, "黑个橄榄两只都摆到托盘里。",
  A(q="两只都要", o="黑个橄榄", d="黑个托盘"),
  sort(2, [2, 5], 20), "quantity:both en-values dialect:ge")
E(1, B, "台子上橄榄有几只？",
  A(loc="台子上", o="橄榄"),
  cnt(5), "question:count inside en-values")
E(1, B, "橙子摆到白个碗里。",
  A(o="橙子", d="白个碗", q="一只"),
  sort(1, [17], 21), "polysemy:orange en-values dialect:ge")
E(1, B, "大个量酒器摆到左边那只桶里。",
  A(o="大个量酒器", d="左边那只桶", q="一只"),
  sort(1, [6], 18), "size en-values dialect:ge")
E(2, B, "那只小个量酒器摆到碗里。",
  A(o="黑个那只", d="碗", q="一只，黑个"),
  sort(1, [8], 21), "choice size en-values dialect:ge")
E(2, B, "那只杯垫摆到右边个桶里。",
  A(o="白个那只", d="右边个桶", q="一只，白个"),
  sort(1, [15], 19), "choice en-values dialect:ge",
  chk=lambda s: {'to': rank(s.conts('bucket'), 'right')})
E(2, B, "柠檬摆到托盘里。",
  A(o="没柠檬啊？格么薄荷好嘞", d="托盘", q="一样，薄荷"),
  sort(1, [12], 20), "echo-replace en-values")
E(3, B, "樱桃。",
  A(q="两只都要", d="白个碗", o="台子上个樱桃"),
  sort(2, [10, 11], 21), "quantity inside fragment:obj en-values")
E(3, B, "里头是啥西？",
  A(loc="左边那只桶", d="左边那只桶"),
  objs([24]), "question:what inside en-values")
E(3, B, "中间那只橄榄。",
  A(d="右边个桶，空个那只", o="中间那只", q="一只"),
  sort(1, [3], 19), "location:middle container:state en-values",
  chk=lambda s: middle(s.loose('olive')))
E(4, B, "四只绿橄榄。",
  A(q="台子上就三只？格么三只", d="左边个桶", o="台子上绿个橄榄"),
  sort(3, [1, 3, 4], 18), "quantity inside en-values")
E(4, B, "摆到桶里。",
  A(o="开瓶器", q="一只开瓶器", d="右边那只"),
  sort(1, [13], 19), "fragment:obj choice:des en-values")

# parcel_counter: 包裹 parcel, 明信片 postcard, 信 letter, 写字板 clipboard
E(1, P, "大个包裹摆到盒子里。",
  A(o="大个包裹", d="棕色个盒子", q="一只"),
  sort(1, [5], 14), "size en-values dialect:ge")
E(1, P, "篮子里有啥西物事？",
  A(loc="黄个篮子", d="黄个篮子"),
  objs([17, 18]), "question:what inside en-values dialect:wushi")
E(1, P, "离你最近个明信片摆到前头个托盘里。",
  A(o="最近那张，蓝个", d="前头那只托盘", q="一张"),
  sort(1, [3], 12), "location:superlative en-values dialect:ge",
  chk=lambda s: {'from': [rank(s.loose('postcard'), 'near')], 'to': rank(s.conts('tray'), 'front')})
E(1, P, "两封信都摆到后头个托盘里。",
  A(q="两封都要", o="台子上两封信", d="后头那只托盘"),
  sort(2, [9, 10], 13), "quantity:both inside en-values dialect:ge")
E(2, P, "那只小个包裹摆到篮子里。",
  A(o="白个那只", d="篮子", q="一只，白个"),
  sort(1, [7], 15), "choice size inside en-values dialect:ge")
E(2, P, "包裹拿一只摆到右边个托盘里。",
  A(o="随便哪只", d="前头那只", q="一只"),
  sort(1, [5, 6, 7], 12), "quantity choice:des en-values dialect:ge")
E(2, P, "红个明信片摆到盒子里。",
  A(o="说错嘞，黄个明信片", d="盒子", q="一张，黄个"),
  sort(1, [4], 14), "correction en-values dialect:ge")
E(3, P, "明信片。",
  A(q="统统要", d="篮子", o="台子上个明信片"),
  sort(4, [1, 2, 3, 4], 15), "quantity:all inside fragment:obj en-values")
E(3, P, "中间那只包裹。",
  A(d="后头那只托盘", o="中间那只，小个棕色个", q="一只"),
  sort(1, [6], 13), "location:middle en-values",
  chk=lambda s: middle(s.loose('parcel')))
E(4, P, "三封信。",
  A(q="台子上就两封？格么两封", d="盒子", o="台子上个信"),
  sort(2, [9, 10], 14), "quantity inside en-values")
E(4, P, "摆到托盘里去。",
  A(o="写字板", q="一块写字板", d="前头那只"),
  sort(1, [11], 12), "fragment:obj choice:des en-values")

# bike_stand: 撬胎棒 lever, 齿轮 cog, 曲柄 crank, 辐条 spoke, 油 oil, 尾灯 taillight
E(1, K, "大个齿轮摆到左边个盒子里。",
  A(o="大个黑齿轮", d="左边个盒子", q="一只"),
  sort(1, [6], 15), "size en-values dialect:ge")
E(1, K, "托盘里有几样物事？",
  A(loc="蓝个托盘", d="蓝个托盘"),
  cnt(2), "question:count inside en-values dialect:wushi")
E(1, K, "尾灯摆到桶里。",
  A(o="红个尾灯", d="灰个桶", q="一只"),
  sort(1, [13], 17), "plain en-values")
E(1, K, "蓝个撬胎棒当中那根，摆到右边个盒子里。",
  A(o="蓝个当中那根", d="右边个盒子", q="一根"),
  sort(1, [2], 16), "location:middle en-values dialect:ge",
  chk=lambda s: middle(s.loose('lever', 'blue')))
E(2, K, "辐条拿一根摆到黑盒子里。",
  A(o="随便哪根", d="右边那只", q="一根"),
  sort(1, [10, 11], 16), "quantity choice:des en-values")
E(2, K, "那只小个齿轮摆到桶里。",
  A(o="银色个那只", d="桶", q="一只，银色个"),
  sort(1, [8], 17), "choice size inside en-values dialect:ge")
E(2, K, "链条摆到托盘里。",
  A(o="没链条啊？格么曲柄", d="托盘", q="一根曲柄"),
  sort(1, [9], 14), "echo-replace en-values")
E(3, K, "黄个撬胎棒。",
  A(q="架子上两根都要", d="右边个盒子", o="架子上黄个撬胎棒"),
  sort(2, [3, 5], 16), "quantity inside en-values dialect:ge")
E(3, K, "摆到左边个盒子里。",
  A(o="那瓶油", q="一瓶油", d="左边个盒子"),
  sort(1, [12], 15), "fragment:obj en-values dialect:ge")
E(3, K, "最右边那根撬胎棒。",
  A(d="桶", o="最右边那根，黄个", q="一根"),
  sort(1, [5], 17), "location:superlative en-values",
  chk=lambda s: rank(s.loose('lever'), 'right'))
E(4, K, "七根撬胎棒。",
  A(q="架子上就五根？格么五根", d="左边个盒子", o="架子上个撬胎棒"),
  sort(5, [1, 2, 3, 4, 5], 15), "quantity inside en-values")
E(4, K, "白颜色个物事摆在哪里，晓得伐？",
  A(o="说错嘞，红个尾灯", loc="架子上"),
  objs([13]), "question:where correction en-values dialect:xiaode dialect:fa dialect:where dialect:ge dialect:wushi")
