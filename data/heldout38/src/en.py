"""English episodes, typed by hand. Persona: a fast, terse expert (mechanic, tailor, toy-shop stocker):
clipped imperatives, digits, quantities, exclusions, two commands in one line, bare corrections."""
from common import A, D, L, O, Q, cnt, ep, objs, sort, EPISODES

PB, CT, TR = "parts_bench", "craft_table", "toy_restock"

# ---------------------------------------------------------------- parts_bench (en)
# gaskets 1 blk 2 blk 3 red 4 blk 5 red (front row, left->right); 20 blk in box 19
# bearings 6 big silver, 7 small silver, 8 small black; caliper 9 red
# pistons 10, 11 silver (21 in box 19); pulley 12 black; dipstick 13 yellow
# back row: hose 14 black, hose 15 red, belt 16 black
# trays 17 (front left) 18 (front right) grey; box 19 red back left; bin 22 yellow back right
ep(PB, 1, "plain", "Caliper into the yellow bin.", {}, sort(1, [9], 22))
ep(PB, 1, "quantity:both inside", "Both pistons, red box.", Q("both."), sort(2, [10, 11], 19))
ep(PB, 1, "quantity", "2 black gaskets to the left tray.", {}, sort(2, [1, 2, 4], 17))
ep(PB, 1, "quantity:all-but", "Gaskets, all but two, into the right tray.", Q("3 of them."),
   sort(3, [1, 2, 3, 4, 5], 18))
ep(PB, 1, "conjunction", "Red hose to the yellow bin. Black belt too.", {}, sort(2, [15, 16], 22))
ep(PB, 1, "correction size", "Big bearing, left tray. No — right.", {}, sort(1, [6], 18))
ep(PB, 1, "location:middle", "Middle gasket into the red box.", {}, sort(1, [3], 19),
   [("from", "gasket", {}, "mid")])
ep(PB, 1, "location:ordinal", "Second black gasket from the left, right tray.", {}, sort(1, [2], 18),
   [("from", "gasket", {"color": "black"}, ("l", 2))])
ep(PB, 1, "location:superlative", "Gasket closest to you, left tray.", {}, sort(1, [3], 17),
   [("from", "gasket", {}, "near")])
ep(PB, 1, "exclusion location:row", "Everything in the back row except the belt, yellow bin.",
   Q("both hoses."), sort(2, [14, 15], 22))
ep(PB, 1, "size", "Small silver bearing into the red box.", {}, sort(1, [7], 19))
ep(PB, 1, "conjunction", "Dipstick and pulley, left tray.", {}, sort(2, [12, 13], 17))
ep(PB, 1, "exclusion inside", "All gaskets except the red ones, yellow bin.", Q("all 3."),
   sort(3, [1, 2, 4], 22))
ep(PB, 1, "location:superlative", "Left piston into the right tray.", {}, sort(1, [10], 18),
   [("from", "piston", {}, "left")])
ep(PB, 1, "quantity", "A red gasket, yellow bin.", O("either one."), sort(1, [3, 5], 22))
ep(PB, 1, "plain", "Black hose. Red box.", {}, sort(1, [14], 19))
ep(PB, 1, "correction quantity:both", "Both red gaskets to the left tray — no, yellow bin.", {},
   sort(2, [3, 5], 22))
ep(PB, 1, "conjunction location:superlative", "Rightmost black gasket, right tray. Then the black bearing, same tray.",
   {}, sort(2, [4, 8], 18), [("in", "gasket", {"color": "black"}, "right")])
ep(PB, 1, "question:count inside", "How many gaskets on the bench?", L("on the bench."), cnt(5))
ep(PB, 1, "question:what inside", "What's in the red box?", {}, objs([20, 21]))
ep(PB, 1, "question:where inside", "Where are the pistons?", {}, objs([10, 11, 21]))

ep(PB, 2, "quantity", "3 red gaskets into the left tray.", Q("2 then."), sort(2, [3, 5], 17))
ep(PB, 2, "echo-replace", "Blue hose, right tray.", O("no blue? red then."), sort(1, [15], 18))
ep(PB, 2, "echo-replace fragment:des", "Caliper into the grey bin.", D("yellow one then."), sort(1, [9], 22))
ep(PB, 2, "echo-replace", "Pulley into the basket.", D("no basket? red box."), sort(1, [12], 19))
ep(PB, 2, "choice location:superlative", "The silver piston to the yellow bin.", O("left one."),
   sort(1, [10], 22), [("from", "piston", {}, "left")])
ep(PB, 2, "choice fragment:des location:superlative", "Black gasket, grey tray.", A(O("rightmost."), D("right.")),
   sort(1, [4], 18), [("from", "gasket", {"color": "black"}, "right"), ("to", "tray", {}, "right")])
ep(PB, 2, "quantity", "Hoses, all 3, into the red box.", Q("both then."), sort(2, [14, 15], 19))
ep(PB, 2, "size echo-replace", "Big black bearing to the left tray.", O("small then, the black one."),
   sort(1, [8], 17))
ep(PB, 2, "echo-replace", "Green dipstick, yellow bin.", O("the yellow one."), sort(1, [13], 22))
ep(PB, 2, "correction fragment:des", "Dipstick to the left bin.", D("no — right."), sort(1, [13], 22))
ep(PB, 2, "choice fragment:des", "Black belt into the grey tray.", D("left."), sort(1, [16], 17),
   [("to", "tray", {}, "left")])
ep(PB, 2, "choice location:superlative", "Red gasket to the right tray.", O("the one on the right."),
   sort(1, [5], 18), [("from", "gasket", {"color": "red"}, "right")])
ep(PB, 2, "quantity", "2 pulleys into the yellow bin.", Q("1 then."), sort(1, [12], 22))
ep(PB, 2, "quantity correction inside", "4 black gaskets, left tray — no, right.", Q("3 of them."),
   sort(3, [1, 2, 4], 18))
ep(PB, 2, "question:count", "How many blue bearings?", O("blue."), cnt(0))
ep(PB, 2, "question:where echo-replace", "Where's the green hose?", O("red then."), objs([15]))
ep(PB, 2, "location:middle echo-replace", "Middle bearing, bucket.", D("no bucket? left tray then."),
   sort(1, [7], 17), [("from", "bearing", {}, "mid")])
ep(PB, 2, "exclusion location:row", "Back row, all but the hoses, into the bowl.", D("no bowl. yellow bin."),
   sort(1, [16], 22))

ep(PB, 3, "quantity:both", "Grab pistons.", A(Q("both."), D("right tray.")), sort(2, [10, 11], 18))
ep(PB, 3, "fragment:obj", "Caliper.", A(Q("just the 1."), D("yellow bin.")), sort(1, [9], 22))
ep(PB, 3, "quantity", "Red gaskets.", A(Q("both."), D("left tray.")), sort(2, [3, 5], 17))
ep(PB, 3, "quantity:all-but", "Black gaskets into the red box.", Q("all but one."), sort(2, [1, 2, 4], 19))
ep(PB, 3, "fragment:obj location:superlative", "The red one at the back, right tray.", O("the hose."),
   sort(1, [15], 18))
ep(PB, 3, "fragment:obj", "Move the yellow one.", A(O("dipstick."), D("left tray.")), sort(1, [13], 17))
ep(PB, 3, "size quantity", "Small bearings — 2 of them.", D("red box."), sort(2, [7, 8], 19))
ep(PB, 3, "plain", "Put the belt away.", A(Q("1."), D("grey tray, right.")), sort(1, [16], 18))
ep(PB, 3, "quantity", "Gaskets. 3 of them.", D("yellow bin."), sort(3, [1, 2, 3, 4, 5], 22))
ep(PB, 3, "question:count fragment:obj inside", "How many?", A(O("gaskets, on the bench."), L("on the bench.")), cnt(5))
ep(PB, 3, "question:where fragment:obj size", "Where's the big one?", O("the bearing."), objs([6]))
ep(PB, 3, "location:superlative", "Take the piston on the right.", A(D("yellow bin."), Q("1.")), sort(1, [11], 22),
   [("from", "piston", {}, "right")])
ep(PB, 3, "location:ordinal", "Second gasket from the right.", A(Q("1."), D("left tray.")), sort(1, [4], 17),
   [("from", "gasket", {}, ("r", 2))])

ep(PB, 4, "quantity inside", "Grab 3 pistons.", A(Q("2 then."), D("red box.")), sort(2, [10, 11], 19))
ep(PB, 4, "echo-replace location:superlative", "Blue gasket.", A(O("red then, the right one."), D("yellow bin.")),
   sort(1, [5], 22), [("from", "gasket", {"color": "red"}, "right")])
ep(PB, 4, "choice fragment:des", "The hose.", A(O("black."), D("right tray.")), sort(1, [14], 18))
ep(PB, 4, "quantity:all echo-replace", "Bearings into the bucket.", A(Q("all 3."), D("no bucket — left tray.")),
   sort(3, [6, 7, 8], 17))
ep(PB, 4, "echo-replace", "Green belt.", A(O("black then."), D("red box.")), sort(1, [16], 19))
ep(PB, 4, "quantity", "Red gaskets, 3 of them.", A(Q("both then."), D("right tray.")), sort(2, [3, 5], 18))
ep(PB, 4, "choice size", "The silver one.", A(O("big bearing."), D("yellow bin.")), sort(1, [6], 22))
ep(PB, 4, "quantity choice fragment:des", "Black bearings, grey tray.", A(Q("just the 1."), D("left.")),
   sort(1, [8], 17))
ep(PB, 4, "location:middle", "Middle hose.", A(O("the red one."), D("yellow bin.")), sort(1, [15], 22),
   [("from", "hose", {}, "nomid")])
ep(PB, 4, "exclusion quantity", "4 gaskets, not the black ones.", A(Q("2 then, both red."), D("left tray.")),
   sort(2, [3, 5], 17))
ep(PB, 4, "echo-replace", "Silver hose.", A(O("no silver? black then."), D("right tray.")), sort(1, [14], 18))

# ---------------------------------------------------------------- craft_table (en)
# toggles 1 blue 2 brown 3 blue 4 blue (front row, even); 17 blue in basket 12; 18 brown in bowl 15
# yarn 5 big red, 6 small red, 7 small green (16 small green in basket 12); awl 8 silver
# felt 9 green, 10 pink; lace 11 white
# baskets 12 (back left) 13 (back right) brown; box 14 pink front left; bowl 15 green front right
ep(CT, 1, "plain", "Awl into the pink box.", {}, sort(1, [8], 14))
ep(CT, 1, "quantity inside", "3 blue toggles, left basket.", {}, sort(3, [1, 3, 4], 12))
ep(CT, 1, "size", "Big yarn, right basket.", {}, sort(1, [5], 13))
ep(CT, 1, "quantity:both", "Both felts into the green bowl.", {}, sort(2, [9, 10], 15))
ep(CT, 1, "location:middle", "The middle blue toggle, pink box.", {}, sort(1, [3], 14),
   [("from", "toggle", {"color": "blue"}, "mid")])
ep(CT, 1, "quantity:all-but inside", "Toggles, all but one, into the bowl.", Q("3."), sort(3, [1, 2, 3, 4], 15))
ep(CT, 1, "conjunction", "Lace and the awl — right basket.", {}, sort(2, [8, 11], 13))
ep(CT, 1, "correction size", "Small red yarn to the green bowl — no, pink box.", {}, sort(1, [6], 14))
ep(CT, 1, "plain", "Pink felt into the basket on the left.", {}, sort(1, [10], 12),
   [("to", "basket", {}, "left")])
ep(CT, 1, "location:ordinal", "Toggle 2nd from the right, right basket.", {}, sort(1, [3], 13),
   [("from", "toggle", {}, ("r", 2))])
ep(CT, 1, "exclusion location:row", "Everything in row 2 except the awl, left basket.", Q("all 3."),
   sort(3, [5, 6, 7], 12))
ep(CT, 1, "inside", "Green yarn, green bowl.", {}, sort(1, [7], 15))
ep(CT, 1, "conjunction location:superlative", "Leftmost felt, right basket. Lace too.", {}, sort(2, [9, 11], 13),
   [("in", "felt", {}, "left")])
ep(CT, 1, "question:count inside", "How many toggles on the table?", L("on the table."), cnt(4))
ep(CT, 1, "question:what inside", "What's in the left basket?", {}, objs([16, 17]))
ep(CT, 1, "question:where", "Where is the lace?", {}, objs([11]))

ep(CT, 2, "quantity inside", "2 brown toggles, pink box.", Q("1 then."), sort(1, [2], 14))
ep(CT, 2, "echo-replace", "Blue yarn into the right basket.", O("no blue? green then."), sort(1, [7], 13))
ep(CT, 2, "choice size", "The red yarn, left basket.", O("small one."), sort(1, [6], 12))
ep(CT, 2, "echo-replace", "Awl into the tray.", D("no tray — pink box."), sort(1, [8], 14))
ep(CT, 2, "choice fragment:des", "The felt into the brown basket.",
   A(O("the green one."), Q("1, the green one."), D("the one on the right.")),
   sort(1, [9], 13))
ep(CT, 2, "quantity inside", "4 blue toggles to the green bowl.", Q("3 then."), sort(3, [1, 3, 4], 15))
ep(CT, 2, "echo-replace", "White felt, pink box.", O("pink felt then."), sort(1, [10], 14))
ep(CT, 2, "fragment:des", "Lace into the blue bowl.", D("green, then."), sort(1, [11], 15))
ep(CT, 2, "location:middle location:ordinal", "Middle toggle into the right basket.", O("2nd from the left."),
   sort(1, [2], 13), [("from", "toggle", {}, "nomid"), ("from", "toggle", {}, ("l", 2))])
ep(CT, 2, "size echo-replace", "Big green yarn, left basket.", O("small then."), sort(1, [7], 12))
ep(CT, 2, "exclusion quantity", "Toggles except the brown one, all 4, into the pink box.", Q("3 then."),
   sort(3, [1, 3, 4], 14))
ep(CT, 2, "choice location:superlative fragment:des", "The blue toggle into the brown basket.",
   A(O("leftmost."), D("left.")), sort(1, [1], 12),
   [("from", "toggle", {"color": "blue"}, "left"), ("to", "basket", {}, "left")])
ep(CT, 2, "question:count", "How many red felts?", O("red."), cnt(0))
ep(CT, 2, "question:where echo-replace", "Where's the red awl?", O("silver, then."), objs([8]))
ep(CT, 2, "quantity:both choice", "Both yarns into the box.", A(O("the 2 red ones."), Q("the 2 red ones.")),
   sort(2, [5, 6], 14))

ep(CT, 3, "quantity:all", "Toggles into the left basket.", Q("all of them."), sort(4, [1, 2, 3, 4], 12))
ep(CT, 3, "fragment:obj", "Lace.", A(Q("the 1."), D("right basket.")), sort(1, [11], 13))
ep(CT, 3, "fragment:obj", "The pink one.", A(O("the felt."), D("left basket.")), sort(1, [10], 12))
ep(CT, 3, "quantity", "Red yarn.", A(Q("both."), D("green bowl.")), sort(2, [5, 6], 15))
ep(CT, 3, "plain", "Move the awl.", D("basket, right one."), sort(1, [8], 13))
ep(CT, 3, "size quantity", "Small yarns, 2 of them.", D("pink box."), sort(2, [6, 7], 14))
ep(CT, 3, "location:superlative", "Felt on the right.", A(Q("1."), D("right basket.")), sort(1, [10], 13),
   [("from", "felt", {}, "right")])
ep(CT, 3, "quantity", "Blue toggles.", A(Q("three of them."), D("pink box.")), sort(3, [1, 3, 4], 14))
ep(CT, 3, "exclusion location:row", "Everything in the front row but the brown one.", A(Q("all 3."), D("green bowl.")),
   sort(3, [1, 3, 4], 15))
ep(CT, 3, "question:count fragment:obj", "How many red ones?", O("yarn."), cnt(2))
ep(CT, 3, "question:where fragment:obj", "Where's the silver thing?", O("the awl."), objs([8]))

ep(CT, 4, "quantity inside", "Grab 5 toggles.", A(Q("4 then, all on the table."), D("left basket.")),
   sort(4, [1, 2, 3, 4], 12))
ep(CT, 4, "echo-replace", "Blue felt.", A(O("green then."), D("right basket.")), sort(1, [9], 13))
ep(CT, 4, "choice size", "The yarn.", A(O("big one."), D("pink box.")), sort(1, [5], 14))
ep(CT, 4, "quantity", "Lace, 2 of them.", A(Q("just 1."), D("green bowl.")), sort(1, [11], 15))
ep(CT, 4, "location:middle", "Middle felt.", A(O("the pink one."), D("left basket.")), sort(1, [10], 12),
   [("from", "felt", {}, "nomid")])
ep(CT, 4, "quantity:both inside", "Both brown toggles.", A(Q("the 1 on the table then."), D("right basket.")),
   sort(1, [2], 13))
ep(CT, 4, "quantity choice fragment:des inside", "Green yarns, into the brown basket.", A(Q("just 1."), D("right.")),
   sort(1, [7], 13))
ep(CT, 4, "choice location:superlative", "The blue one.", A(O("rightmost toggle."), D("green bowl.")),
   sort(1, [4], 15), [("from", "toggle", {"color": "blue"}, "right")])
ep(CT, 4, "echo-replace size", "White yarn.", A(O("red then, the small one."), D("pink box.")), sort(1, [6], 14))
ep(CT, 4, "quantity", "Felts, 3.", A(Q("both then."), D("left basket.")), sort(2, [9, 10], 12))

# ---------------------------------------------------------------- toy_restock (en)
# kazoos 1 red 2 red 3 yellow 4 blue 5 red (front row); 18 red in box 17; 20 blue in bin 14
# slinkies 6 big silver, 7 small silver, 8 small pink (19 small pink in box 17); boomerang 9 orange
# kaleidoscopes 10 blue, 11 yellow; harmonicas 12 silver, 13 red
# bins 14 (front left), 15 (back left) blue, same y; tray 16 orange front right; box 17 white back right
ep(TR, 1, "plain", "Boomerang into the orange tray.", {}, sort(1, [9], 16))
ep(TR, 1, "quantity inside", "3 red kazoos into the white box.", {}, sort(3, [1, 2, 5], 17))
ep(TR, 1, "quantity:all-but", "Red kazoos, all but one, front bin.", Q("2."), sort(2, [1, 2, 5], 14),
   [("to", "bin", {}, "front")])
ep(TR, 1, "location:middle", "The middle kazoo, back bin.", {}, sort(1, [3], 15),
   [("from", "kazoo", {}, "mid"), ("to", "bin", {}, "back")])
ep(TR, 1, "location:middle", "The middle red kazoo, orange tray.", {}, sort(1, [2], 16),
   [("from", "kazoo", {"color": "red"}, "mid")])
ep(TR, 1, "size inside", "Big slinky to the white box.", {}, sort(1, [6], 17))
ep(TR, 1, "quantity:both", "Both harmonicas, back bin.", {}, sort(2, [12, 13], 15))
ep(TR, 1, "location:superlative", "Kaleidoscope nearest you, front bin.", {}, sort(1, [11], 14),
   [("from", "kaleidoscope", {}, "near")])
ep(TR, 1, "conjunction inside", "Blue kazoo and the blue kaleidoscope — white box.", {}, sort(2, [4, 10], 17))
ep(TR, 1, "size quantity:both", "Small slinkies, both, into the orange tray.", {}, sort(2, [7, 8], 16))
ep(TR, 1, "correction location:ordinal", "Second kazoo from the left, back bin — no, front.", {}, sort(1, [2], 14),
   [("from", "kazoo", {}, ("l", 2))])
ep(TR, 1, "exclusion location:row", "Everything in row 3 except the harmonicas, white box.", Q("both."),
   sort(2, [10, 11], 17))
ep(TR, 1, "conjunction", "Red harmonica into the orange tray. Yellow kaleidoscope too.", {}, sort(2, [11, 13], 16))
ep(TR, 1, "fragment:obj", "The orange one into the white box.", O("boomerang."), sort(1, [9], 17))
ep(TR, 1, "location:superlative", "Rightmost kazoo, front bin.", {}, sort(1, [5], 14),
   [("from", "kazoo", {}, "right")])
ep(TR, 1, "question:count inside", "How many kazoos on the table?", L("on the table."), cnt(5))
ep(TR, 1, "question:what inside", "What's in the white box?", {}, objs([18, 19]))
ep(TR, 1, "question:where inside", "Where are the pink slinkies?", {}, objs([8, 19]))

ep(TR, 2, "quantity inside", "4 red kazoos, orange tray.", Q("3 then."), sort(3, [1, 2, 5], 16))
ep(TR, 2, "echo-replace", "Green kazoo to the back bin.", O("yellow then."), sort(1, [3], 15))
ep(TR, 2, "choice fragment:des", "Boomerang into the blue bin.", D("the back one."), sort(1, [9], 15),
   [("to", "bin", {}, "back")])
ep(TR, 2, "choice location:superlative", "The red kazoo, white box.", O("leftmost."), sort(1, [1], 17),
   [("from", "kazoo", {"color": "red"}, "left")])
ep(TR, 2, "choice echo-replace", "Harmonica into the basket.", A(O("silver."), D("no basket? orange tray.")),
   sort(1, [12], 16))
ep(TR, 2, "size echo-replace", "Big pink slinky, front bin.", O("small then."), sort(1, [8], 14))
ep(TR, 2, "echo-replace", "Silver kaleidoscope to the orange tray.", O("blue then."), sort(1, [10], 16))
ep(TR, 2, "correction fragment:des", "Yellow kaleidoscope, right bin.", D("no — the back one."), sort(1, [11], 15),
   [("to", "bin", {}, "back")])
ep(TR, 2, "quantity", "3 kaleidoscopes into the white box.", Q("both then."), sort(2, [10, 11], 17))
ep(TR, 2, "location:middle fragment:des", "Middle slinky, green tray.", D("orange then."), sort(1, [7], 16),
   [("from", "slinky", {}, "mid")])
ep(TR, 2, "location:middle", "Middle harmonica into the back bin.", O("the red one."), sort(1, [13], 15),
   [("from", "harmonica", {}, "nomid")])
ep(TR, 2, "exclusion quantity", "Kazoos except the red ones, all 3, front bin.", Q("2 then."), sort(2, [3, 4], 14))
ep(TR, 2, "location:superlative fragment:des", "The slinky on the left to the red box.", D("white then."),
   sort(1, [6], 17), [("from", "slinky", {}, "left")])
ep(TR, 2, "question:count", "How many green slinkies?", O("green."), cnt(0))
ep(TR, 2, "question:where echo-replace", "Where's the yellow harmonica?", O("red then."), objs([13]))

ep(TR, 3, "quantity", "Red kazoos.", A(Q("three of them."), D("back bin.")), sort(3, [1, 2, 5], 15))
ep(TR, 3, "quantity:both", "Kaleidoscopes into the orange tray.", Q("both."), sort(2, [10, 11], 16))
ep(TR, 3, "fragment:obj", "The boomerang.", A(Q("1."), D("back bin.")), sort(1, [9], 15))
ep(TR, 3, "size quantity", "Slinkies, small.", A(Q("2."), D("white box.")), sort(2, [7, 8], 17))
ep(TR, 3, "fragment:obj location:row", "The silver one in row 3.", A(O("harmonica."), D("front bin.")),
   sort(1, [12], 14))
ep(TR, 3, "plain", "Yellow kazoo.", A(Q("1."), D("orange tray.")), sort(1, [3], 16))
ep(TR, 3, "quantity:both", "Harmonicas.", A(Q("both."), D("white box.")), sort(2, [12, 13], 17))
ep(TR, 3, "location:ordinal", "Kazoo second from the right.", A(Q("1."), D("back bin.")), sort(1, [4], 15),
   [("from", "kazoo", {}, ("r", 2))])
ep(TR, 3, "fragment:obj size", "The big one.", A(O("the slinky."), D("orange tray.")), sort(1, [6], 16))
ep(TR, 3, "question:where fragment:obj", "Where is the orange one?", O("boomerang."), objs([9]))
ep(TR, 3, "exclusion location:row", "Everything in the front row except the red ones.", A(Q("both."), D("back bin.")),
   sort(2, [3, 4], 15))

ep(TR, 4, "quantity", "2 yellow kazoos.", A(Q("1 then."), D("front bin.")), sort(1, [3], 14))
ep(TR, 4, "choice", "The kazoo.", A(O("the blue one."), D("white box.")), sort(1, [4], 17))
ep(TR, 4, "echo-replace", "Green boomerang.", A(O("orange then."), D("back bin.")), sort(1, [9], 15))
ep(TR, 4, "quantity choice fragment:des", "Slinkies into the blue bin.",
   A(Q("both silver ones."), O("the silver ones, both."), D("front.")), sort(2, [6, 7], 14))
ep(TR, 4, "echo-replace", "Red kaleidoscope.", A(O("yellow then."), D("orange tray.")), sort(1, [11], 16))
ep(TR, 4, "quantity", "Harmonicas, 3 of them.", A(Q("both then."), D("back bin.")), sort(2, [12, 13], 15))
ep(TR, 4, "location:middle", "Middle kaleidoscope.", A(O("the left one."), D("white box.")), sort(1, [10], 17),
   [("from", "kaleidoscope", {}, "nomid"), ("from", "kaleidoscope", {}, "left")])
ep(TR, 4, "quantity:both inside", "Pink slinkies, both.", A(Q("1 then."), D("front bin.")), sort(1, [8], 14))
ep(TR, 4, "quantity inside", "Blue kazoos.", A(Q("just the 1 on the table."), D("orange tray.")), sort(1, [4], 16))
ep(TR, 4, "exclusion echo-replace", "Kazoos but not red, to the bowl.", A(Q("both."), D("no bowl — back bin.")),
   sort(2, [3, 4], 15))
ep(TR, 4, "choice", "The silver thing.", A(O("the harmonica."), D("front bin.")), sort(1, [12], 14))
