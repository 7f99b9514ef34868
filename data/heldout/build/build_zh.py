from common import *
O, B, M, W = "orchard", "breakfast", "market_cn", "workshop"
BOWL, BUCKET, TRAY = 8, 9, 10
LBOX, RBOX, BASKET = 10, 11, 12
MBOWL, MBASKET, MBOX = 9, 10, 11
LBIN, MBIN, RBIN = 10, 11, 12

# ---------------- dataset 1 ----------------
E(1, M, "把大桃子放到碗里。",
  SA("大桃子", "一个", "放碗里", "左边的碗", "大的那个"), sort(1, s(M, name="peach", size="big"), MBOWL))
E(1, M, "帮我把那个绿色的芒果搁到篮子里吧。",
  SA("绿芒果", "一个", "篮子里", "右边的篮子", "绿色的那个"), sort(1, s(M, name="mango", color="green"), MBASKET))
E(1, M, "草莓都装进盒子里。",
  SA("草莓", "全部", "盒子里", "后面的盒子", "全部"), sort(3, s(M, name="strawberry"), MBOX))
E(1, M, "碗里有什么？", QA(loc="碗里", interr="有什么"), objs(s(M, place=MBOWL)))
E(1, M, "桌子上有几个草莓？", QA(loc="桌子上", obj="草莓", interr="几个"), cnt(len(s(M, name="strawberry"))))
E(1, M, "猕猴桃在哪儿？", QA(obj="猕猴桃", interr="在哪儿"), objs(s(M, name="kiwi", place=None)))
E(1, M, "把最远的草莓扔到篮子里。",
  SA("最远的草莓", "一个", "篮子里", "右边的篮子", "最远的那个"), sort(1, s(M, name="strawberry", pick="farthest"), MBASKET))
E(1, M, "嗯，那个，把俩桃子都挪到后面的盒子里。",
  SA("两个桃子", "两个都要", "盒子里", "后面的盒子", "两个都要"), sort(2, s(M, name="peach"), MBOX))
E(1, M, "拿一个草莓放进碗里。",
  SA("草莓", "一个", "碗里", "左边的碗", "随便哪个", Obj_color="随便哪个", Obj_size="随便哪个"), sort(1, s(M, name="strawberry"), MBOWL))
E(1, M, "桌上有什么？", QA(loc="桌子上", interr="有什么"), objs(s(M)))
E(1, M, "篮子里有几个李子？", QA(loc="篮子里", obj="李子", interr="几个"), cnt(len(s(M, name="plum", place=MBASKET))))
E(1, M, "把桌上的李子放到碗里。",
  SA("桌上的李子", "一个", "碗里", "左边的碗", "桌子上的那个"), sort(1, s(M, name="plum"), MBOWL))
E(1, M, "后面的盒子里有什么？", QA(loc="后面的盒子里", interr="有什么"), objs(s(M, place=MBOX)))
E(1, O, "把大桃子放进水桶里。",
  SA("大桃子", "一个", "水桶里", "右边的水桶", "大的那个"), sort(1, s(O, name="peach", size="big"), BUCKET))
E(1, O, "请把两个紫色的李子都摆到托盘上。",
  SA("紫色的李子", "两个", "托盘上", "后面的托盘", "两个都要"), sort(2, s(O, name="plum", color="purple"), TRAY))
E(1, O, "托盘上有什么？", QA(loc="托盘上", interr="有什么"), objs(s(O, place=TRAY)))
E(1, O, "把最近的桃子放到碗里。",
  SA("最近的桃子", "一个", "碗里", "左边的碗", "最近的那个"), sort(1, s(O, name="peach", pick="nearest"), BOWL))
E(1, O, "红色的李子在哪里？", QA(obj="红色的李子", interr="在哪里"), objs(s(O, name="plum", color="red")))
E(1, B, "把两个大鸡蛋装进左边的箱子。",
  SA("大鸡蛋", "两个", "箱子里", "左边的", "两个都要"), sort(2, s(B, name="egg", size="big"), LBOX))
E(1, B, "麻烦把蓝色的杯子放到篮子里。",
  SA("蓝杯子", "一个", "篮子里", "后面的篮子", "蓝色的那个"), sort(1, s(B, name="cup", color="blue"), BASKET))
E(1, B, "桌子上有几个鸡蛋？", QA(loc="桌子上", obj="鸡蛋", interr="几个"), cnt(len(s(B, name="egg"))))
E(1, B, "右边的箱子里有什么？", QA(loc="右边的箱子里", interr="有什么"), objs(s(B, place=RBOX)))
E(1, B, "把大番茄挪到右边的箱子里。",
  SA("大番茄", "一个", "右边的箱子", "右边的", "大的那个"), sort(1, s(B, name="tomato", size="big"), RBOX))
E(1, B, "柠檬在哪儿？", QA(obj="柠檬", interr="在哪儿"), objs(s(B, name="lemon", place=None)))
E(1, W, "把红色的大杯子放进中间的桶里。",
  SA("红色的大杯子", "一个", "中间的桶", "中间的", "红色的那个"), sort(1, s(W, name="cup", color="red", size="big"), MBIN))
E(1, W, "把两个白杯子都放到右边的桶里。",
  SA("白杯子", "两个都要", "右边的桶", "右边的", "两个都要"), sort(2, s(W, name="cup", color="white"), RBIN))
E(1, W, "桌上有几个罐子？", QA(loc="桌子上", obj="罐子", interr="几个"), cnt(len(s(W, name="can"))))
E(1, W, "把左边的球扔进左边的桶里。",
  SA("左边的球", "一个", "左边的桶", "左边的", "左边那个"), sort(1, s(W, name="ball", pick="left"), LBIN))

# ---------------- dataset 2 ----------------
E(2, M, "把三个桃子放到碗里。",
  SA("两个桃子", "那就两个都放吧", "碗里", "左边的碗", "两个都要"), sort(2, s(M, name="peach"), MBOWL))
E(2, M, "把红色的芒果放进篮子里。",
  SA("不好意思，是黄色的芒果", "一个", "篮子里", "右边的篮子", "黄色的那个"), sort(1, s(M, name="mango", color="yellow"), MBASKET))
E(2, M, "把那个草莓放进盒子里。",
  SA("右边的草莓", "一个", "盒子里", "后面的盒子", "右边那个"), sort(1, s(M, name="strawberry", pick="right"), MBOX))
E(2, M, "把小桃子放到水桶里。",
  SA("小桃子", "一个", "那就放篮子里吧", "右边的篮子", "小的那个"), sort(1, s(M, name="peach", size="small"), MBASKET))
E(2, M, "把四个草莓都放进碗里。",
  SA("草莓", "那就三个都放", "碗里", "左边的碗", "全部"), sort(3, s(M, name="strawberry"), MBOWL))
E(2, M, "紫色的桃子在哪儿？", QA(obj="我是说粉色的大桃子", interr="在哪儿"), objs(s(M, name="peach", size="big")))
E(2, M, "桌上有几个苹果？", QA(loc="桌子上", obj="苹果", interr="几个"), cnt(0))
E(2, M, "把李子放进托盘里。",
  SA("桌上的李子", "一个", "那放盒子里", "后面的盒子", "桌子上的那个"), sort(1, s(M, name="plum"), MBOX))
E(2, M, "把香蕉放进碗里。",
  SA("我说错了，是桌上的李子", "一个", "碗里", "左边的碗", "桌子上的那个"), sort(1, s(M, name="plum"), MBOWL))
E(2, O, "把三个小桃子都放进碗里。",
  SA("小桃子", "那就两个", "碗里", "左边的碗", "两个都要"), sort(2, s(O, name="peach", size="small"), BOWL))
E(2, O, "把绿色的李子搁到托盘上。",
  SA("不好意思，是红色的李子", "一个", "托盘上", "后面的托盘", "红色的那个"), sort(1, s(O, name="plum", color="red"), TRAY))
E(2, O, "把那个紫色的李子扔到水桶里。",
  SA("后面那个紫色的李子", "一个", "水桶里", "右边的水桶", "后面那个"), sort(1, s(O, name="plum", color="purple", pick="back"), BUCKET))
E(2, O, "把猕猴桃放到篮子里。",
  SA("猕猴桃", "一个", "放托盘上吧", "后面的托盘", "猕猴桃"), sort(1, s(O, name="kiwi"), TRAY))
E(2, B, "把五个鸡蛋都装到篮子里。",
  SA("鸡蛋", "那就四个都装", "篮子里", "后面的篮子", "全部"), sort(4, s(B, name="egg"), BASKET))
E(2, B, "把小的棕色鸡蛋放进碗里。",
  SA("小的棕色鸡蛋", "一个", "左边的箱子", "左边的", "小的那个"), sort(1, s(B, name="egg", color="brown", size="small"), LBOX))
E(2, B, "把大的绿番茄放到右边箱子里。",
  SA("是小的那个绿番茄", "一个", "右边的箱子", "右边的", "绿色的那个"), sort(1, s(B, name="tomato", color="green"), RBOX))
E(2, B, "把那个白鸡蛋放进中间的箱子里。",
  SA("小的白鸡蛋", "一个", "左边的箱子", "左边的", "前面那个"), sort(1, s(B, name="egg", color="white", pick="front"), LBOX))
E(2, B, "中间的箱子里有什么？",
  QA(loc="右边的箱子", interr="有什么", Des_location="右边的"), objs(s(B, place=RBOX)))
E(2, B, "黄色的杯子在哪儿？", QA(obj="蓝色的杯子", interr="在哪儿"), objs(s(B, name="cup")))
E(2, W, "把小的红杯子放进左边的桶里。",
  SA("大的红杯子", "一个", "左边的桶", "左边的", "红色的那个"), sort(1, s(W, name="cup", color="red"), LBIN))
E(2, W, "把三个罐子都放进右边的桶里。",
  SA("罐子", "那就俩", "右边的桶", "右边的", "两个都要"), sort(2, s(W, name="can"), RBIN))
E(2, W, "把绿苹果放到中间的桶里。",
  SA("不好意思，是大红苹果", "一个", "中间的桶", "中间的", "大的那个"), sort(1, s(W, name="apple", size="big"), MBIN))
E(2, W, "把橙色的球放到前面的桶里。",
  SA("橙色的球", "一个", "右边那个桶", "右边那个", "橙色的那个"), sort(1, s(W, name="ball", color="orange"), RBIN))
E(2, W, "蓝色的球在哪儿？", QA(obj="黄色的那个球", interr="在哪儿"), objs(s(W, name="ball", color="yellow")))
E(2, W, "桌上有几个紫色的罐子？", QA(loc="桌子上", obj="紫色的罐子", interr="几个"), cnt(0))
E(2, W, "把那个白杯子放到碗里。",
  SA("最近的白杯子", "一个", "左边的桶", "左边的", "最近的那个"), sort(1, s(W, name="cup", color="white", pick="nearest"), LBIN))

# ---------------- dataset 3 ----------------
E(3, M, "我要桃子。",
  SA("桃子", "两个都要", "放碗里", "左边的碗", "两个都要"), sort(2, s(M, name="peach"), MBOWL))
E(3, M, "我想要草莓。",
  SA("草莓", "拿俩就行", "篮子里", "右边的篮子", "随便哪个", Obj_color="随便哪个", Obj_size="随便哪个"), sort(2, s(M, name="strawberry"), MBASKET))
E(3, M, "把黄芒果拿走。",
  SA("黄芒果", "一个", "放盒子里", "后面的盒子", "黄色的那个"), sort(1, s(M, name="mango", color="yellow"), MBOX))
E(3, M, "这里面有什么？", QA(loc="碗里", interr="有什么", Des_name="碗"), objs(s(M, place=MBOWL)))
E(3, M, "红色的有几个？", QA(loc="桌子上", obj="红色的草莓", interr="几个"), cnt(len(s(M, color="red"))))
E(3, M, "把它放到篮子里。",
  SA("绿色的芒果", "一个", "篮子里", "右边的篮子", "绿色的那个"), sort(1, s(M, name="mango", color="green"), MBASKET))
E(3, M, "把大桃子……嗯……放到那个……",
  SA("大桃子", "一个", "碗里", "左边的碗", "大的那个"), sort(1, s(M, name="peach", size="big"), MBOWL))
E(3, M, "我要李子。",
  SA("桌上的李子", "就一个", "放盒子里", "后面的盒子", "桌子上的那个"), sort(1, s(M, name="plum"), MBOX))
E(3, M, "把最近的草莓拿起来。",
  SA("最近的草莓", "一个", "放碗里", "左边的碗", "最近的那个"), sort(1, s(M, name="strawberry", pick="nearest"), MBOWL))
E(3, O, "我要小桃子。",
  SA("小桃子", "两个都要", "托盘上", "后面的托盘", "两个都要"), sort(2, s(O, name="peach", size="small"), TRAY))
E(3, O, "把猕猴桃挪一下。",
  SA("猕猴桃", "一个", "挪到水桶里", "右边的水桶", "猕猴桃"), sort(1, s(O, name="kiwi"), BUCKET))
E(3, O, "碗里有几个？", QA(loc="碗里", obj="芒果", interr="几个"), cnt(len(s(O, place=BOWL))))
E(3, O, "把紫色的李子装起来。",
  SA("紫色的李子", "两个都装", "装到碗里", "左边的碗", "两个都装"), sort(2, s(O, name="plum", color="purple"), BOWL))
E(3, O, "放两个到水桶里。",
  SA("紫色的李子", "两个", "水桶里", "右边的水桶", "两个都要"), sort(2, s(O, name="plum", color="purple"), BUCKET))
E(3, O, "把李子都放进去。",
  SA("所有的李子", "全部", "托盘上", "后面的托盘", "全部"), sort(3, s(O, name="plum"), TRAY))
E(3, B, "我想要鸡蛋。",
  SA("鸡蛋", "全部", "后面的篮子", "后面的", "全部"), sort(4, s(B, name="egg"), BASKET))
E(3, B, "把蓝杯子拿走。",
  SA("蓝杯子", "一个", "放左边的箱子里", "左边的", "蓝色的那个"), sort(1, s(B, name="cup", color="blue"), LBOX))
E(3, B, "箱子里有什么？", QA(loc="右边的箱子", interr="有什么", Des_location="右边的"), objs(s(B, place=RBOX)))
E(3, B, "把仨番茄放进去。",
  SA("三个番茄", "三个都放", "放篮子里", "后面的篮子", "全部"), sort(3, s(B, name="tomato"), BASKET))
E(3, B, "有几个棕色的鸡蛋？", QA(loc="桌子上", obj="棕色的鸡蛋", interr="几个"), cnt(len(s(B, name="egg", color="brown"))))
E(3, B, "把红罐子放进……",
  SA("红罐子", "一个", "右边的箱子", "右边的", "罐子"), sort(1, s(B, name="can"), RBOX))
E(3, W, "我要白杯子。",
  SA("白杯子", "俩都要", "中间的桶", "中间的", "两个都要"), sort(2, s(W, name="cup", color="white"), MBIN))
E(3, W, "把球放进右边的桶里。",
  SA("球", "两个都放", "右边的桶", "右边的", "两个都要"), sort(2, s(W, name="ball"), RBIN))
E(3, W, "桶里有什么？", QA(loc="中间的桶", interr="有什么", Des_location="中间的"), objs(s(W, place=MBIN)))
E(3, W, "把那个小苹果拿起来。",
  SA("小苹果", "一个", "扔进左边的桶", "左边的", "小的那个"), sort(1, s(W, name="apple", size="small"), LBIN))
E(3, W, "拿两个放到左边的桶里。",
  SA("罐子", "两个", "左边的桶", "左边的", "两个都要"), sort(2, s(W, name="can"), LBIN))
E(3, W, "有几个杯子？", QA(loc="桌子上", obj="杯子", interr="几个"), cnt(len(s(W, name="cup"))))

# ---------------- dataset 4 ----------------
E(4, M, "我要三个桃子。",
  SA("桃子", "那就两个", "碗里", "左边的碗", "两个都要"), sort(2, s(M, name="peach"), MBOWL))
E(4, M, "把蓝色的芒果拿走。",
  SA("绿色的芒果", "一个", "放盒子里", "后面的盒子", "绿色的那个"), sort(1, s(M, name="mango", color="green"), MBOX))
E(4, M, "把那个草莓挪一下。",
  SA("最左边的草莓", "一个", "挪到篮子里", "右边的篮子", "最左边那个"), sort(1, s(M, name="strawberry", pick="left"), MBASKET))
E(4, M, "那个橙色的在哪儿？", QA(obj="我是说黄芒果", interr="在哪儿"), objs(s(M, name="mango", color="yellow")))
E(4, M, "我要五个草莓。",
  SA("草莓", "那就三个都要", "篮子", "右边的篮子", "全部"), sort(3, s(M, name="strawberry"), MBASKET))
E(4, M, "把它放到桶里。",
  SA("小桃子", "一个", "那就放碗里", "左边的碗", "小的那个"), sort(1, s(M, name="peach", size="small"), MBOWL))
E(4, M, "把紫色的芒果放进去。",
  SA("黄色的芒果", "一个", "篮子里", "右边的篮子", "黄色的那个"), sort(1, s(M, name="mango", color="yellow"), MBASKET))
E(4, M, "把仨桃子都拿走。",
  SA("两个桃子", "那就俩", "盒子", "后面的盒子", "两个都要"), sort(2, s(M, name="peach"), MBOX))
E(4, M, "把草莓放到托盘上。",
  SA("草莓", "拿一个就行", "那放碗里", "左边的碗", "随便哪个", Obj_color="随便哪个", Obj_size="随便哪个"), sort(1, s(M, name="strawberry"), MBOWL))
E(4, O, "我要四个李子。",
  SA("所有的李子", "那就全部", "水桶", "右边的水桶", "全部"), sort(3, s(O, name="plum"), BUCKET))
E(4, O, "把黄色的桃子拿走。",
  SA("粉色的大桃子", "一个", "托盘上", "后面的托盘", "大的那个"), sort(1, s(O, name="peach", size="big"), TRAY))
E(4, O, "把那个桃子拿过去。",
  SA("最右边的桃子", "一个", "放碗里", "左边的碗", "最右边那个"), sort(1, s(O, name="peach", pick="right"), BOWL))
E(4, O, "我要两个猕猴桃。",
  SA("猕猴桃", "那就一个", "水桶", "右边的水桶", "猕猴桃"), sort(1, s(O, name="kiwi"), BUCKET))
E(4, O, "绿色的在哪儿？", QA(obj="我说的是猕猴桃", interr="在哪儿", Obj_color="我说的是棕色的猕猴桃"), objs(s(O, name="kiwi")))
E(4, B, "我要六个番茄。",
  SA("番茄", "那就三个都要", "左边的箱子", "左边的", "全部"), sort(3, s(B, name="tomato"), LBOX))
E(4, B, "把绿色的鸡蛋拿走。",
  SA("不好意思，是小的白鸡蛋", "一个", "篮子", "后面的篮子", "小的那个"), sort(1, s(B, name="egg", color="white", size="small"), BASKET))
E(4, B, "把俩都放进碗里。",
  SA("大鸡蛋", "两个", "那放右边的箱子", "右边的", "两个都要"), sort(2, s(B, name="egg", size="big"), RBOX))
E(4, B, "大的番茄，两个。",
  SA("大番茄", "那就一个", "篮子", "后面的篮子", "大的那个"), sort(1, s(B, name="tomato", size="big"), BASKET))
E(4, B, "把黄杯子拿起来。",
  SA("蓝色的杯子", "一个", "右边的箱子", "右边的", "蓝色的那个"), sort(1, s(B, name="cup", color="blue"), RBOX))
E(4, B, "把那俩白色的放到水桶里。",
  SA("白鸡蛋", "两个", "左边的箱子", "左边的", "两个都要"), sort(2, s(B, name="egg", color="white"), LBOX))
E(4, W, "我要三个苹果。",
  SA("苹果", "俩都要", "中间的桶", "中间的", "两个都要"), sort(2, s(W, name="apple"), MBIN))
E(4, W, "把绿色的杯子拿走。",
  SA("红色的大杯子", "一个", "右边的桶", "右边的", "红色的那个"), sort(1, s(W, name="cup", color="red"), RBIN))
E(4, W, "把那个球拿走。",
  SA("最远的球", "一个", "左边的桶", "左边的", "最远的那个"), sort(1, s(W, name="ball", pick="farthest"), LBIN))
E(4, W, "紫色的在哪儿？", QA(obj="我是说银色的罐子", interr="在哪儿"), objs(s(W, name="can", color="silver")))
E(4, W, "装五个罐子。",
  SA("罐子", "那就俩", "右边的桶", "右边的", "两个都要"), sort(2, s(W, name="can"), RBIN))
E(4, W, "把小的红杯子搬走。",
  SA("大的红杯子", "一个", "中间的桶", "中间的", "红色的那个"), sort(1, s(W, name="cup", color="red"), MBIN))

if __name__ == "__main__":
    if "show" in sys.argv: show()
    else: write("zh", f"{ROOT}/zh.jsonl")
