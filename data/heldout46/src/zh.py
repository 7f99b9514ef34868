# Blind set 46, Chinese, typed by hand (not translated). Persona: a Northeastern (东北) speaker typing
# with a pinyin IME in a hurry: no punctuation, 搁/整/啥/咋/嘎哈/哪嘎达/俺/贼/麻溜/嗯呐/得嘞/俩/仨,
# occasional homophone slips (再 for 在, 得 for 的, 像框 for 相框, 存贮卡, 以下 for 一下).
# d S | say | expect | answers | kind | check
TABLE = r"""
# ---------------- zh_zhaoxiangguan (Z) ----------------
1 Z | 把那个大的黑镜头搁左边篮子里 | s 1 6 14 | | size location:side regional | to=s.left(s.sel('篮子',cont=True))
1 Z | 黄胶卷都给俺整到白托盘里 | s 3 1,2,4 17 | | quantity:all inside regional | from=s.sel('胶卷','黄')
1 Z | 那个红相机带搁红盒子里头 | s 1 9 16 | | regional
1 Z | 麻溜把银色那个滤镜搁右边篮子里 | s 1 13 15 | | location:side regional | to=s.right(s.sel('篮子',cont=True))
1 Z | 俩黑胶卷都搁盒子里 | s 2 3,5 16 | | quantity:both regional | from=s.sel('胶卷','黑')
1 Z | 中间那个胶卷整托盘里去 | s 1 3 17 | | location:middle regional | from=s.mid(s.sel('胶卷'))
1 Z | 离你最近那个黄胶卷搁左边篮子里 | s 1 4 14 | | location:superlative | from=s.near(s.sel('胶卷','黄'))
1 Z | 把小白镜头放再右边篮子里 | s 1 8 15 | | size ime-slip
1 Z | 拿一张蓝存贮卡搁托盘里 | s 1 10,12 17 | | quantity inside ime-slip | from=s.sel('存储卡','蓝')
1 Z | 从左边数第二张存储卡搁红盒子里 | s 1 11 16 | | location:ordinal | from=s.nth_left(s.sel('存储卡'),2)
1 Z | 红存储卡和红相机带都搁右边篮子里 | s 2 9,11 15 | | conjunction
1 Z | 最右边那个胶卷给俺整盒子里去 | s 1 5 16 | | location:superlative regional | from=s.right(s.sel('胶卷'))
1 Z | 小的那个黑镜头搁托盘里麻溜得 | s 1 7 17 | | size regional ime-slip | from=s.sel('镜头','黑','small')
1 Z | 桌上那俩蓝存储卡都搁左边篮子里 | s 2 10,12 14 | | quantity:both inside | from=s.sel('存储卡','蓝')
1 Z | 中间那个黄胶卷搁右边篮子里 | s 1 2 15 | | location:middle | from=s.mid(s.sel('胶卷','黄'))
1 Z | 第二排最左边那个搁托盘里 | s 1 6 17 | O=那个大黑镜头 | location:row location:superlative name-less | from=s.left(s.row(2))
1 Z | 左边数第三个胶卷搁红盒子里得嘞 | s 1 3 16 | | location:ordinal regional | from=s.nth_left(s.sel('胶卷'),3)
1 Z | 桌上有几个胶卷啊 | c 5 | | question:count inside | count=len(s.sel('胶卷'))
1 Z | 红盒子里都有啥 | o 18,19 | | question:what inside regional | objs=s.inside(16)
1 Z | 蓝存储卡都在哪嘎达呢 | o 10,12,19 | | question:where inside regional | objs=s.all('存储卡','蓝')
2 Z | 把那个大白镜头搁左边篮子里 | s 1 8 14 | O=那就小的呗 | size
2 Z | 那个绿相机带搁盒子里 | s 1 9 16 | O=整错了 红的 | colour correction regional
2 Z | 四个黄胶卷都搁托盘里 | s 3 1,2,4 17 | q=那就仨呗 | quantity inside regional
2 Z | 那个黑胶卷搁右边篮子里 | s 1 5 15 | O=最右边那个 | choice location:superlative | from=s.right(s.sel('胶卷','黑'))
2 Z | 那个滤镜搁蓝篮子里 | s 1 13 14 | D=左边那个 | choice destination
2 Z | 那张红存储卡搁桶里 | s 1 11 17 | D=没有桶啊 那就托盘呗 | echo-replace destination
2 Z | 那个黄镜头搁托盘里 | s 1 8 17 | O=白的 白得那个 | colour correction ime-slip
2 Z | 那张蓝存储卡搁红盒子里 | s 1 10 16 | O=左边那张 | choice inside | from=s.left(s.sel('存储卡','蓝'))
2 Z | 四张存储卡都搁右边篮子里 | s 3 10,11,12 15 | q=那就仨 | quantity inside
2 Z | 那个小黑镜头搁黄托盘里 | s 1 7 17 | D=白的那个托盘 俺瞅错了 | destination correction regional
2 Z | 中间那个黑胶卷搁左边篮子里 | s 1 5 14 | O=右边那个 | location:middle choice | from=s.right(s.sel('胶卷','黑'))
2 Z | 那个镜头搁盒子里 | s 1 6,7,8 16 | O=随便哪个都行 | choice
2 Z | 那个红滤镜搁托盘里 | s 1 13 17 | O=银色的 俺看岔了 | colour correction regional
2 Z | 桌上有几个绿胶卷 | c 0 | | question:count colour
2 Z | 白存储卡在哪呢 | o 10,12,19 | O=整错了 是蓝的 | question:where colour correction inside regional
2 Z | 那个红相机带搁前面那个篮子里 | s 1 9 15 | D=右边那个 | choice destination
3 Z | 那个白镜头 | s 1 8 14 | D=搁左边篮子里 | plain
3 Z | 黄胶卷 | s 2 1,2,4 17 | q=整俩; D=托盘 | quantity regional
3 Z | 把滤镜收起来 | s 1 13 16 | D=红盒子 | plain
3 Z | 黑镜头搁右边篮子里 | s 2 6,7 15 | q=俩都要 | quantity
3 Z | 红的那个搁托盘里 | s 1 9 17 | O=相机带 | name-less choice
3 Z | 那个大镜头 | s 1 6 15 | D=右边那个篮子 | size
3 Z | 银色的那个给俺收了 | s 1 13 17 | O=滤镜; D=托盘 | name-less regional
3 Z | 中间那张存储卡 | s 1 11 14 | D=左边篮子 | location:middle | from=s.mid(s.sel('存储卡'))
3 Z | 桌上黄的有几个 | c 3 | O=胶卷 | question:count name-less inside | count=len(s.sel(color='黄'))
3 Z | 把相机带收了 | s 1 9 14 | D=左边篮子 | plain
3 Z | 胶卷都收了 | s 5 1,2,3,4,5 17 | D=托盘 | quantity:all inside | from=s.sel('胶卷')
3 Z | 最左边那个胶卷 | s 1 1 16 | D=红盒子 | location:superlative | from=s.left(s.sel('胶卷'))
3 Z | 银色的那个在哪嘎达 | o 13 | O=滤镜 | question:where name-less regional
4 Z | 那个绿镜头 | s 1 7 17 | O=黑的 小的那个; D=托盘 | colour correction
4 Z | 胶卷搁碗里 | s 1 1,2,3,4,5 16 | q=一个; D=没有碗啊 那就盒子 | quantity echo-replace destination
4 Z | 那个黑胶卷 | s 1 3 15 | O=左边那个; D=右边篮子 | choice | from=s.left(s.sel('胶卷','黑'))
4 Z | 那个大白镜头 | s 1 8 14 | O=小的就行; D=左边篮子 | size
4 Z | 六个胶卷 | s 5 1,2,3,4,5 17 | q=那就五个 全要; D=托盘 | quantity inside
4 Z | 中间那个黑胶卷 | s 1 5 16 | O=最右边那个; D=盒子 | location:middle choice | from=s.right(s.sel('胶卷','黑'))
4 Z | 那个金色滤镜 | s 1 13 15 | O=银的; D=右边篮子 | colour correction
4 Z | 那张蓝存储卡 | s 1 12 17 | O=右边那张; D=托盘 | choice | from=s.right(s.sel('存储卡','蓝'))
4 Z | 仨蓝存储卡 | s 2 10,12 14 | q=俩; D=左边篮子 | quantity inside regional
4 Z | 把那个黄相机带收了 | s 1 9 16 | O=红的; D=盒子 | colour correction
4 Z | 那个镜头 | s 1 7 15 | O=小的黑的那个; D=前面右边那个篮子 | choice destination
4 Z | 绿的都在哪嘎达 | o 10,12,19 | O=整错了 蓝的存储卡 | question:where name-less colour correction inside regional | objs=s.all('存储卡','蓝')
# ---------------- zh_chongyindian (C) ----------------
1 C | 那个大红像框搁托盘里 | s 1 6 17 | | size ime-slip
1 C | 银电池都整到后面那个篮子里 | s 3 1,2,4 15 | | quantity:all inside regional | from=s.sel('电池','银') && to=s.back(s.sel('篮子',cont=True))
1 C | 那本黄相册搁前面篮子里 | s 1 9 14 | | location:side | to=s.front(s.sel('篮子',cont=True))
1 C | 俩黑电池都搁托盘里 | s 2 3,5 17 | | quantity:both | from=s.sel('电池','黑')
1 C | 中间那个电池搁盒子里 | s 1 3 16 | | location:middle | from=s.mid(s.sel('电池'))
1 C | 中间那个银电池搁后面篮子里 | s 1 2 15 | | location:middle | from=s.mid(s.sel('电池','银'))
1 C | 离你最近那个黑镜头盖搁托盘里 | s 1 12 17 | | location:superlative | from=s.near(s.sel('镜头盖','黑'))
1 C | 把那个小白相框放再前面那个篮子里 | s 1 8 14 | | size ime-slip
1 C | 拿一个黑镜头盖搁绿盒子里 | s 1 10,12 16 | | quantity inside | from=s.sel('镜头盖','黑')
1 C | 从右边数第二个电池搁托盘里 | s 1 4 17 | | location:ordinal | from=s.nth_right(s.sel('电池'),2)
1 C | 那个遥控器和那个白镜头盖都搁后面篮子里 | s 2 11,13 15 | | conjunction
1 C | 最左边那个电池给俺搁盒子里 | s 1 1 16 | | location:superlative regional | from=s.left(s.sel('电池'))
1 C | 桌上那俩黑镜头盖都搁前面篮子里 | s 2 10,12 14 | | quantity:both inside | from=s.sel('镜头盖','黑')
1 C | 俩红相框都搁托盘里 | s 2 6,7 17 | | quantity:both | from=s.sel('相框','红')
1 C | 第三排最右边那个搁盒子里 | s 1 13 16 | O=遥控器 | location:row location:superlative name-less | from=s.right(s.row(3))
1 C | 那个小红相框整以下 整到后面篮子里去 | s 1 7 15 | | size ime-slip regional
1 C | 离你最近那个电池搁前面那个篮子里 | s 1 3 14 | | location:superlative | from=s.near(s.sel('电池'))
1 C | 桌上有几个电池 | c 5 | | question:count inside | count=len(s.sel('电池'))
1 C | 绿盒子里装的啥 | o 18,19 | | question:what inside regional | objs=s.inside(16)
1 C | 黑镜头盖都在哪呢 | o 10,12,19 | | question:where inside | objs=s.all('镜头盖','黑')
2 C | 那个大白相框搁托盘里 | s 1 8 17 | O=小的就行 | size
2 C | 那本红相册搁盒子里 | s 1 9 16 | O=黄的 整错了 | colour correction regional
2 C | 四个银电池都搁托盘里 | s 3 1,2,4 17 | q=那就仨呗 | quantity inside regional
2 C | 那个黑电池搁后面篮子里 | s 1 5 15 | O=最右边那个 | choice location:superlative | from=s.right(s.sel('电池','黑'))
2 C | 那个遥控器搁黄篮子里 | s 1 13 15 | D=后面那个 | choice destination
2 C | 那个白镜头盖搁碗里 | s 1 11 17 | D=没有碗啊 那就托盘 | echo-replace destination
2 C | 那个红遥控器搁托盘里 | s 1 13 17 | O=黑的 黑的 | colour correction
2 C | 那个黑镜头盖搁盒子里 | s 1 10 16 | O=左边那个 | choice inside | from=s.left(s.sel('镜头盖','黑'))
2 C | 仨红相框都搁前面篮子里 | s 2 6,7 14 | q=俩 | quantity regional
2 C | 那本相册搁蓝盒子里 | s 1 9 16 | D=绿的那个盒子 | destination correction
2 C | 中间那个黑电池搁前面篮子里 | s 1 3 14 | O=左边那个 | location:middle choice | from=s.left(s.sel('电池','黑'))
2 C | 那个相框搁托盘里 | s 1 6 17 | O=大的那个 | choice size
2 C | 那个银色遥控器搁后面篮子里 | s 1 13 15 | O=黑的 | colour correction
2 C | 桌上有几个绿电池 | c 0 | | question:count colour
2 C | 黄镜头盖在哪 | o 11 | O=白的 看岔了 | question:where colour correction regional
2 C | 那个小红相框搁右边那个篮子里 | s 1 7 14 | D=前面那个 | choice destination
3 C | 那本相册 | s 1 9 17 | D=托盘 | plain
3 C | 银电池搁前面篮子里 | s 2 1,2,4 14 | q=俩 | quantity inside
3 C | 那个遥控器给俺收了 | s 1 13 16 | D=盒子 | regional
3 C | 红相框 | s 2 6,7 15 | q=都要; D=后面篮子 | quantity
3 C | 白的那个搁前面篮子里 | s 1 11 14 | O=镜头盖 | name-less choice
3 C | 那个大相框 | s 1 6 15 | D=后面那个篮子 | size
3 C | 黄的那本收了 | s 1 9 17 | O=相册; D=托盘 | name-less
3 C | 中间那个镜头盖 | s 1 11 16 | D=盒子 | location:middle | from=s.mid(s.sel('镜头盖'))
3 C | 桌上银的有几个 | c 3 | O=电池 | question:count name-less inside | count=len(s.sel(color='银'))
3 C | 黑镜头盖 | s 1 10,12 17 | q=一个; D=托盘 | quantity inside
3 C | 最右边那个电池 | s 1 5 14 | D=前面那个篮子 | location:superlative | from=s.right(s.sel('电池'))
3 C | 电池都收了 | s 5 1,2,3,4,5 17 | D=托盘 | quantity:all inside | from=s.sel('电池')
3 C | 红的都在哪嘎达 | o 6,7 | O=相框 | question:where name-less regional | objs=s.all(color='红')
4 C | 那个黄相框 | s 1 8 17 | O=白的那个; D=托盘 | colour correction
4 C | 电池搁桶里 | s 2 1,2,3,4,5 16 | q=俩; D=没桶 那就盒子 | quantity echo-replace destination
4 C | 那个黑镜头盖 | s 1 12 15 | O=右边那个; D=后面篮子 | choice | from=s.right(s.sel('镜头盖','黑'))
4 C | 那个大白相框 | s 1 8 14 | O=小的; D=前面篮子 | size
4 C | 五个黑电池 | s 2 3,5 17 | q=俩都要; D=托盘 | quantity
4 C | 中间那个黑电池 | s 1 5 16 | O=右边那个; D=盒子 | location:middle choice | from=s.right(s.sel('电池','黑'))
4 C | 那个绿遥控器 | s 1 13 15 | O=黑的; D=后面篮子 | colour correction
4 C | 那个红相框 | s 1 7 17 | O=小的那个; D=托盘 | choice size
4 C | 那个相框 | s 1 8 15 | O=白的; D=后面那个篮子 | choice
4 C | 那个蓝镜头盖 | s 1 11 16 | O=白的; D=盒子 | colour correction
4 C | 那俩镜头盖 | s 2 10,12 14 | O=黑的那俩; D=前面那个篮子 | choice quantity inside
4 C | 桌上紫的有几个 | c 0 | O=电池 | question:count name-less colour
4 C | 蓝的那个在哪 | o 11 | O=白的那个镜头盖 | question:where name-less colour correction
# ---------------- English-valued maps ----------------
1 P | 那个大黑镜头搁红篮子里 | s 1 6 19 | | size
1 P | 俩银电池都搁托盘里 | s 2 1,3 18 | | quantity:both inside | from=s.sel('battery','silver')
1 P | 那个白镜头盖搁左边那个灰盒子里 | s 1 15 16 | | location:side
1 P | 托盘里有啥 | o 20,21 | | question:what inside regional | objs=s.inside(18)
2 P | 那个银滤镜搁灰盒子里 | s 1 13 17 | D=右边那个 | choice destination
2 P | 那个大白镜头搁篮子里 | s 1 8 19 | O=小的 | size
2 P | 仨蓝存储卡都搁红篮子里 | s 2 10,12 19 | q=俩 | quantity inside regional
3 P | 黑电池 | s 3 2,4,5 19 | q=仨都要; D=红篮子 | quantity regional
3 P | 那个红相机带 | s 1 9 16 | D=左边灰盒子 | plain
3 P | 桌上蓝的有几张 | c 2 | O=存储卡 | question:count name-less inside | count=len(s.sel(color='blue'))
4 P | 那个绿镜头盖 | s 1 15 17 | O=白的; D=右边盒子 | colour correction
4 P | 那个黑电池 | s 1 5 18 | O=最右边那个; D=托盘 | choice location:superlative | from=s.right(s.sel('battery','black'))
1 D | 那个大棕瓶子搁蓝色垃圾桶里 | s 1 5 16 | | size
1 D | 黄胶卷都搁前面那个白托盘里 | s 3 1,3,4 13 | | quantity:all inside | from=s.sel('film','yellow')
1 D | 那个红计时器搁黑盒子里 | s 1 8 15 | | plain
1 D | 黑盒子里有啥 | o 17,18 | | question:what inside regional | objs=s.inside(15)
2 D | 那个白瓶子搁托盘里 | s 1 7 14 | D=后面那个 | choice destination
2 D | 那个红夹子搁盒子里 | s 1 10 15 | O=右边那个 | choice inside | from=s.right(s.sel('clip','red'))
2 D | 那个蓝温度计搁垃圾桶里 | s 1 12 16 | O=灰的 | colour correction
3 D | 红夹子 | s 2 9,10 16 | q=俩; D=垃圾桶 | quantity inside
3 D | 那个黑色的胶卷 | s 1 2 14 | D=后面那个托盘 | plain
3 D | 桌上棕色的有几个 | c 2 | O=瓶子 | question:count name-less | count=len(s.sel(color='brown'))
4 D | 那个大白瓶子 | s 1 7 13 | O=小的就行; D=前面托盘 | size
4 D | 中间那个胶卷 | s 1 2 16 | O=黑的那个; D=垃圾桶 | location:middle choice
1 T | 那个灰三脚架搁右边篮子里 | s 1 10 17 | | location:side
1 T | 俩红滤镜都搁白盒子里 | s 2 11,13 18 | | quantity:both inside | from=s.sel('filter','red')
1 T | 那个蓝相机带搁中间那个篮子里 | s 1 9 16 | | location:middle | to=s.mid(s.sel('basket',cont=True))
1 T | 左边篮子里有啥 | o 19,20 | | question:what inside regional | objs=s.inside(15)
2 T | 那个大白闪光灯搁盒子里 | s 1 7 18 | O=小的 | size inside
2 T | 那个三脚架搁棕篮子里 | s 1 10 17 | D=右边那个 | choice destination
2 T | 中间那根数据线搁中间篮子里 | s 1 2 16 | O=白的那根 | location:middle choice
3 T | 黑数据线 | s 2 1,3 18 | q=都要; D=白盒子 | quantity
3 T | 那个大闪光灯 | s 1 5 15 | D=左边篮子 | size
3 T | 那个灰滤镜 | s 1 12 17 | D=右边篮子 | plain
4 T | 那个绿三脚架 | s 1 10 16 | O=灰的; D=中间篮子 | colour correction
4 T | 那个红滤镜 | s 1 11 18 | O=左边那个; D=白盒子 | choice | from=s.left(s.sel('filter','red'))
"""
