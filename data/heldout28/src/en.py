"""English episodes of blind set 28, typed by hand.

Users: elderly, polite, long-winded; they hedge, give reasons, mis-remember colours and correct
themselves, and ask a question before they ask for something.
Scenes: garage_bench (G), pantry_shelf (P), art_class (A); see tools/scene.py for the printout.
"""
from common import E, S, N, W, O, D, Q

G, P, A = "garage_bench", "pantry_shelf", "art_class"
ANY = O("oh, any of them will do, dear", "any of them, it doesn't matter",
        "any of them, it doesn't matter", "any of them will do")

# ----------------------------------------------------------------- garage_bench, dataset 1
E(1, G, "plain quantity",
  "Good afternoon. Could you perhaps put one of the silver screws into the bin on the left, if it's no trouble?",
  S(1, [1, 3, 4], 17), ANY | Q("just the one, please"))
E(1, G, "size reason",
  "My son is mending the garden gate this weekend, so would you kindly take the big red spring and put it in the blue tray for him?",
  S(1, [6], 20))
E(1, G, "plain",
  "I wonder if you could help me, dear. That blue roll of tape there — would you put it in the red box, please?",
  S(1, [13], 19))
E(1, G, "quantity:both reason",
  "Could you be so kind as to put both of the black screws in the bin on the right? They're the wrong sort for my shelf, you see.",
  S(2, [2, 5], 18), Q("both of them, please"), cto="right(C('bin'))")
E(1, G, "question-first",
  "Is that a grey rivet I can see at the back there? Would you put it in the tray for me, please.",
  S(1, [15], 20))
E(1, G, "quantity:all",
  "If it isn't too much bother, I'd like all the screws on the table put into the left bin — all five of them, please.",
  S(5, [1, 2, 3, 4, 5], 17), Q("all five of them"), cto="left(C('bin'))")
E(1, G, "location:middle location:row reason",
  "Could you perhaps put the screw right in the middle of the front row into the red box? I think that's the one I dropped earlier.",
  S(1, [3], 19), chk="mid(L('screw'))")
E(1, G, "location:comparative",
  "Would you mind putting the nail that's closer to you into the blue tray? Thank you ever so much.",
  S(1, [11], 20), chk="near(L('nail'))")
E(1, G, "correction",
  "I'd be grateful if you'd put the red tape — no, goodness me, I mean the yellow tape — into the bin on the right.",
  S(1, [9], 18))
E(1, G, "quantity reason",
  "Could you put two of the silver screws in the red box, please? I only need a couple for the cupboard hinge.",
  S(2, [1, 3, 4], 19), ANY | Q("two, please"))
E(1, G, "location:superlative",
  "The leftmost screw, please, into the right-hand bin — if you don't mind, that is.",
  S(1, [1], 18), chk="left(L('screw'))", cto="right(C('bin'))")
E(1, G, "size reason",
  "Now then, the small silver spring — would you kindly put it in the blue tray? My grandson wants it for his model railway.",
  S(1, [8], 20))
E(1, G, "conjunction reason",
  "Could you put the red tape and the yellow tape in the left bin, please? They're both for the same little job.",
  S(2, [9, 12], 17))
E(1, G, "exclusion",
  "Could you put all the screws except the black ones into the bin on the left, please? The black ones can stay where they are.",
  S(3, [1, 3, 4], 17), Q("all of the silver ones on the table"))
E(1, G, "location:ordinal question-first",
  "Do you see the second screw from the right? I'd like that one in the tray, please, if you'd be so good.",
  S(1, [4], 20), chk="right(L('screw'), 2)")
E(1, G, "quantity distractor",
  "My back isn't what it was, so could you pop a silver nail into the bin on the right for me? Either of them will do, they're just the same.",
  S(1, [10, 11], 18), ANY | Q("just the one"))
E(1, G, "question:count inside",
  "Before we start, dear — could you tell me how many springs there are on the table?",
  N(3))
E(1, G, "question:where",
  "Excuse me, where is the blue tape? I can't quite see it from here without my glasses.",
  W([13]))
E(1, G, "question:what inside",
  "What's inside the red box, if you don't mind my asking?",
  W([21, 22]))
E(1, G, "question:count inside",
  "And how many screws are in the red box, would you say?",
  N(1))

# ----------------------------------------------------------------- garage_bench, dataset 2
E(2, G, "echo-replace",
  "Would you put the green tape in the blue tray, please? It's for the drainpipe.",
  S(1, [13], 20),
  O("the blue one, in the third row", "Oh, is there no green one? Then it must be the blue tape, I'm sorry.",
    "the blue one, dear", "the tape — the blue roll, I mean"))
E(2, G, "quantity echo-replace reason",
  "Could you put three black screws in the left bin, please? I need three for the bracket.",
  S(2, [2, 5], 17), Q("Only two? Well, two will have to do, then."))
E(2, G, "choice",
  "If it's no trouble, please put the silver screw into the red box.",
  S(1, [1], 19),
  O("the one at the far left, please", "silver — the one on the far left",
    "they're all the same size; the one on the far left", "the screw on the far left"),
  chk="left(L('screw', 'silver'))")
E(2, G, "echo-replace",
  "Would you put the big red spring in the basket, please? That's where I always kept them.",
  S(1, [6], 20),
  D("No basket? Oh dear. Then the blue tray will do nicely.", "the blue tray at the back on the right"))
E(2, G, "choice fragment:des",
  "Could you put the yellow tape in the grey bin, please?",
  S(1, [9], 18), D("the grey bin on the right, please", "the one on the right, please"))
E(2, G, "correction",
  "I'd like the red tape put into the green bin, if you'd be so kind.",
  S(1, [12], 17),
  D("Green? No, I'm muddling my colours again — the grey bin on the left, I mean.", "the one on the left"))
E(2, G, "choice",
  "Could you please put the nail into the tray? I keep treading on it.",
  S(1, [10], 20),
  O("the one on the left", "they're both silver — the one on the left",
    "they look the same size to me; the left one", "the nail on the left"),
  chk="left(L('nail'))")
E(2, G, "quantity inside reason",
  "Could you take four silver screws and put them in the right bin? My late husband always kept four handy.",
  S(3, [1, 3, 4], 18), Q("Only three of them on the table? Then three, please."))
E(2, G, "correction",
  "Could you pop the white rivet into the red box?",
  S(1, [15], 19),
  O("the grey one at the back on the left", "White? No, I think it's more of a grey, really — the grey one.",
    "the grey one", "the grey rivet"))
E(2, G, "correction inside",
  "Could you put the small red spring in the bucket, please?",
  S(1, [7], 19), D("A bucket? No — the red box, that's what I meant.", "the red box at the back on the left"))
E(2, G, "choice",
  "Would you mind putting the black screw in the tray?",
  S(1, [5], 20),
  O("the one on the right, dear", "black — the right-hand one", "the same size; the one on the right",
    "the screw on the right"),
  chk="right(L('screw', 'black'))")
E(2, G, "quantity:both size",
  "Could you put both of the big springs in the left bin?",
  S(1, [6], 17), Q("Only one big one? Then just the one, please.") | {"Obj_size": "just the big one, then"})
E(2, G, "echo-replace",
  "Could you put the silver rivet in the black tray, please?",
  S(1, [16], 20), D("Black? Oh, it's blue, is it — the blue tray, then.", "the tray at the back on the right"))
E(2, G, "question-first echo-replace",
  "Do you see the pink tape? Could you put it in the bin on the left?",
  S(1, [12], 17),
  O("the red roll in the middle of the third row", "Not pink? Then it must be the red one I'm thinking of.",
    "the red one", "the red tape"))
E(2, G, "location:middle choice",
  "Could you put the middle black screw into the red box, please?",
  S(1, [2], 19),
  O("the left one of the two, please", "black — the left one", "the left one", "the black screw on the left"),
  chk="left(L('screw', 'black'))")
E(2, G, "question:count",
  "How many green rivets have you got there?",
  N(0))
E(2, G, "question:where echo-replace polysemy:orange",
  "Where has the orange tape got to? I had it here a minute ago.",
  W([12]),
  O("the red one, then, in the third row", "Oh, not orange — the red one, I think.", "the red one",
    "the red tape"))

# ----------------------------------------------------------------- garage_bench, dataset 3
E(3, G, "quantity",
  "Could you help me with the screws? I'd like some silver screws in the left bin.",
  S(2, [1, 3, 4], 17), Q("two, please") | ANY)
E(3, G, "plain",
  "Would you pick up the blue tape for me, please? I can't bend down so well.",
  S(1, [13], 19), D("into the red box, please", "the red box at the back on the left") | Q("just that roll"))
E(3, G, "quantity",
  "I need springs put away in the blue tray, if you would be so kind.",
  S(1, [6, 7, 8], 20), Q("just the one, please") | ANY)
E(3, G, "fragment:des",
  "Could you take the grey rivet for me, please?",
  S(1, [15], 18), D("Oh — into the bin on the right, please", "the bin on the right") | Q("just the one"))
E(3, G, "quantity:both",
  "The nails, please — both of them, if you'd be so kind.",
  S(2, [10, 11], 20), D("put them in the tray, would you", "the blue tray at the back") | Q("both of them"))
E(3, G, "size reason",
  "Could you put the big spring somewhere safe for me? It's a good one, that.",
  S(1, [6], 19), D("the red box will do nicely", "the red box at the back") | Q("just the one"))
E(3, G, "quantity",
  "I'd like a few of the screws in the bin on the right, please, whenever you're ready.",
  S(3, [1, 2, 3, 4, 5], 18), Q("three, if you would") | ANY)
E(3, G, "question-first",
  "Is there a yellow tape on the bench? I'd like it moved, please, it's in my way.",
  S(1, [9], 17), D("the grey bin on the left, please", "the bin on the left") | Q("just the one"))
E(3, G, "location:superlative",
  "The rivet nearest to you — could you pick it up for me, please?",
  S(1, [14], 19), D("into the red box, thank you", "the red box") | Q("just that one"),
  chk="near(L('rivet'))")
E(3, G, "reason",
  "Could you tidy the black screws away for me? They keep rolling about.",
  S(2, [2, 5], 20), Q("both of them") | D("the tray, please", "the blue tray at the back"))
E(3, G, "location:superlative reason",
  "My hands shake a little these days. Could you move the spring that's furthest from you?",
  S(1, [6], 18), D("the grey bin on the right", "the one on the right") | Q("just that one"),
  chk="far(L('spring'))")
E(3, G, "conjunction",
  "Could you move the yellow tape and the blue tape for me, dear?",
  S(2, [9, 13], 19), D("into the red box, please", "the red box at the back"))
E(3, G, "quantity",
  "Screws, please, into the red box — I'm sorting them out for the winter.",
  S(2, [1, 2, 3, 4, 5], 19), Q("two of them") | ANY)

# ----------------------------------------------------------------- garage_bench, dataset 4
E(4, G, "echo-replace",
  "Could you put the green spring somewhere for me? I think it's green, anyway.",
  S(1, [8], 20),
  O("the silver one, on the right", "Not green? Oh, then the silver one, I suppose.", "the small silver one",
    "the silver spring") | D("the blue tray", "the tray at the back on the right") | Q("just the one"))
E(4, G, "quantity",
  "Could I have four nails, please? I'm putting up a picture.",
  S(2, [10, 11], 17), Q("just the two, then") | D("the bin on the left", "the left one"))
E(4, G, "choice location:middle",
  "The screw, please, if you would.",
  S(1, [3], 19),
  O("the one in the very middle", "silver — the middle one", "the middle one", "the screw in the middle")
  | D("the red box", "the red box at the back") | Q("just the one"),
  chk="mid(L('screw'))")
E(4, G, "choice echo-replace",
  "Could you put the tape in the bowl?",
  S(1, [9], 20),
  O("the yellow one nearest you", "the yellow one", "the yellow one", "the yellow tape")
  | D("No bowl? Then the tray, please.", "the blue tray at the back"))
E(4, G, "choice fragment:des quantity",
  "Could you put rivets in the bin for me?",
  S(2, [14, 15, 16], 17), Q("two, please") | ANY | D("the grey bin on the left", "the one on the left"))
E(4, G, "quantity inside",
  "I'd like all four springs moved, please.",
  S(3, [6, 7, 8], 17), Q("Only three? Then the three, please.") | D("into the left bin", "the bin on the left"))
E(4, G, "question-first correction",
  "Do you see the white tape? Could you move it for me?",
  S(1, [9], 18),
  O("the yellow roll nearest you", "Not white, then; I think I meant the yellow one.", "the yellow one",
    "the yellow tape") | D("the grey bin on the right", "the right-hand bin") | Q("just the one"))
E(4, G, "echo-replace",
  "Could you put black screws in the green box?",
  S(2, [2, 5], 19), Q("both of them") | D("Is it red? Then the red box, yes.", "the box at the back on the left"))
E(4, G, "echo-replace",
  "Silver rivets, please, in the basket — if that's not too much trouble.",
  S(1, [16], 20), Q("just the one") | D("No basket? The blue tray will do, then.", "the tray at the back"))
E(4, G, "choice size",
  "Could you pick up the small spring, please?",
  S(1, [8], 19),
  O("the one on the right", "the silver one", "the small silver one", "the small silver spring")
  | D("the red box, please", "the box at the back on the left") | Q("just the one"),
  chk="right(L('spring', size='small'))")
E(4, G, "location:middle choice",
  "Would you be so good as to tidy away the middle nail?",
  S(1, [10], 17),
  O("the one on the left, then", "both silver — the left one", "the left one", "the nail on the left")
  | D("the grey bin on the left", "the left bin") | Q("just the one"),
  chk="left(L('nail'))")

# ----------------------------------------------------------------- pantry_shelf, dataset 1
E(1, P, "polysemy:orange reason",
  "Good morning. Could you perhaps put the orange pouch into the green basket? It's the paprika, I think, and it lives in that basket.",
  S(1, [4], 15))
E(1, P, "size reason",
  "If it's no trouble, could you put the big white canister in the brown basket on the left? That's where the flour goes.",
  S(1, [6], 16), cto="left(C('basket', 'brown'))")
E(1, P, "quantity inside",
  "Would you be so kind as to put one of the red pouches in the box? Any one will do.",
  S(1, [1, 3, 5], 14), ANY | Q("just the one"))
E(1, P, "reason",
  "Could you put the honey into the green basket, dear? I keep it with the breakfast things.",
  S(1, [9], 15))
E(1, P, "quantity:both synonym",
  "I'd like both vinegars put into the crate, please — the brown crate at the front.",
  S(2, [10, 11], 14), Q("both of them"))
E(1, P, "location:middle location:row",
  "Could you kindly put the pouch in the very middle of the front row into the brown basket at the back on the right?",
  S(1, [3], 17), chk="mid(L('pouch'))")
E(1, P, "reason",
  "The noodles, please — could you put them in the basket at the back on the left? My granddaughter is coming for lunch.",
  S(1, [13], 16), Q("just that packet"))
E(1, P, "quantity:all inside",
  "Could you put all the red pouches on the table into the green basket, please — all three of them?",
  S(3, [1, 3, 5], 15), Q("all three"))
E(1, P, "plain reason",
  "Would you mind putting the sack in the front basket? It's only rice, it isn't heavy.",
  S(1, [12], 15), cto="front(C('basket'))")
E(1, P, "question-first",
  "Do you see the green pouch? I'd like it in the box at the front, please.",
  S(1, [2], 14))
E(1, P, "correction",
  "The small green canister — oh, or is it blue? No, no, it's green — could you put it in the brown basket at the back on the right?",
  S(1, [8], 17))
E(1, P, "location:comparative",
  "Could you put the vinegar that's nearer to you into the green basket, please?",
  S(1, [11], 15), chk="near(L('vinegar'))")
E(1, P, "question:count inside",
  "How many pouches are out on the table, may I ask?",
  N(5))
E(1, P, "question:where",
  "Where would the honey be? I can't find it anywhere, and I'm sure I bought some.",
  W([9]))
E(1, P, "question:what inside",
  "What have you got in the brown box, if I may ask?",
  W([18, 19]))
E(1, P, "conjunction polysemy:orange",
  "Could you put the orange pouch and the green pouch into the basket at the back on the left?",
  S(2, [2, 4], 16))
E(1, P, "inside reason",
  "Could you put the two white canisters from the table into the box, please? They go in there with the flour.",
  S(2, [6, 7], 14), Q("both of them"))

# ----------------------------------------------------------------- pantry_shelf, dataset 2
E(2, P, "echo-replace",
  "I'm sorry to trouble you, but could you put the blue pouch in the green basket, please?",
  S(1, [2], 15),
  O("the green one, second from the left", "No blue one? Goodness. Then the green pouch, I suppose.",
    "the green one", "the green pouch"))
E(2, P, "choice",
  "If you have a moment, could you put the red pouch into the brown basket on the left? I use it for soup.",
  S(1, [5], 16),
  O("the one furthest to the right", "red — the rightmost one", "they're all the same; the rightmost one",
    "the red pouch on the far right"),
  chk="right(L('pouch', 'red'))")
E(2, P, "choice fragment:des",
  "Would you put the honey in the basket, please? It always goes in a basket.",
  S(1, [9], 15), D("the green basket at the front", "the one at the front, on the right"))
E(2, P, "quantity inside",
  "Could you put three white canisters into the box, do you think? I'd like them kept together.",
  S(2, [6, 7], 14), Q("Only two on the table? Then the two, please."))
E(2, P, "echo-replace",
  "I'd like the sack put in the bin, please, if it's not too heavy for you.",
  S(1, [12], 17),
  D("Oh, there's no bin? Then the brown basket at the back on the right.", "the basket at the back on the right"))
E(2, P, "choice",
  "Could you put the vinegar in the green basket? I only use it for pickling.",
  S(1, [10], 15),
  O("the one on the left", "both brown; the left one", "the left one", "the vinegar on the left"),
  chk="left(L('vinegar'))")
E(2, P, "correction",
  "Would you put the noodles in the red basket, please? I keep the dry things in there.",
  S(1, [13], 15), D("Red? Oh no, I mean the green basket at the front.", "the front one, on the right"))
E(2, P, "correction size",
  "Excuse me, dear, could you put the small yellow canister in the box?",
  S(1, [8], 14),
  O("the green canister, on the right", "Yellow? Silly me — the small green one.", "the small green one",
    "the small green canister"))
E(2, P, "question:count",
  "How many tins are there on the table? I thought I had a few.",
  N(0))
E(2, P, "choice fragment:des polysemy:orange",
  "Could you perhaps put the orange pouch into the brown basket? I think that's where it belongs.",
  S(1, [4], 16), D("the brown basket on the left", "the one on the left"), cto="left(C('basket', 'brown'))")
E(2, P, "location:middle choice synonym",
  "Would you mind putting the middle vinegar into the crate?",
  S(1, [11], 14),
  O("the one on the right, nearer to you", "brown, the right one", "the right one", "the vinegar on the right"),
  chk="right(L('vinegar'))")
E(2, P, "question:where echo-replace",
  "Where is the purple pouch, dear?",
  W([4]),
  O("the orange one in the front row", "Not purple? Then the orange one, perhaps.", "the orange one",
    "the orange pouch"))
E(2, P, "quantity:both",
  "Could you put both green canisters into the basket at the back on the left, if it's no bother?",
  S(1, [8], 16), Q("Only one green one? Then just that one."))
E(2, P, "correction",
  "Would you be so kind as to put the green sack in the basket at the back on the right?",
  S(1, [12], 17),
  O("the sack in the back row", "Green? No, it's white, isn't it — the white sack.", "the sack", "the sack"))
E(2, P, "choice size",
  "Could you put the canister in the box, please? I've been meaning to tidy it for weeks.",
  S(1, [6], 14), O("the big one on the left", "the big white one", "the big one", "the big white canister"))

# ----------------------------------------------------------------- pantry_shelf, dataset 3
E(3, P, "quantity",
  "I wonder, would you mind — I'd like some red pouches in the green basket, please.",
  S(2, [1, 3, 5], 15), Q("two, please") | ANY)
E(3, P, "plain",
  "Could you pick up the honey for me, dear?",
  S(1, [9], 14), D("into the brown box at the front, please", "the box at the front on the left") | Q("just the one"))
E(3, P, "size inside",
  "The small white canister, please — I'd like it put away before my daughter comes.",
  S(1, [7], 16), D("the brown basket on the left", "the basket at the back on the left") | Q("just the one"))
E(3, P, "reason",
  "Could you move the vinegars for me? My daughter says they're in the way.",
  S(2, [10, 11], 15), Q("both of them") | D("the green basket", "the basket at the front on the right"))
E(3, P, "quantity",
  "Pouches, please, into the basket at the back on the right — I do like to keep them together.",
  S(3, [1, 2, 3, 4, 5], 17), Q("three of them") | ANY)
E(3, P, "polysemy:orange fragment:obj",
  "Could you put the orange one somewhere, please?",
  S(1, [4], 14),
  O("the orange pouch") | D("the brown box at the front", "the box at the front on the left") | Q("just the one"))
E(3, P, "question-first",
  "Is the sack very heavy? If not, could you move it for me?",
  S(1, [12], 16), D("the brown basket at the back on the left", "the one at the back on the left") | Q("just the one"))
E(3, P, "location:superlative",
  "I'd like the pouch on the far left moved, please.",
  S(1, [1], 15), D("into the green basket, please", "the green one at the front") | Q("just that one"),
  chk="left(L('pouch'))")
E(3, P, "size",
  "Could you put the big canister away, do you think? It's the flour, and I shan't need it today.",
  S(1, [6], 17), D("the basket at the back on the right", "the one at the back on the right") | Q("just the one"))
E(3, P, "conjunction",
  "Would you put the noodles and the honey away somewhere for me? They've been sitting out since breakfast.",
  S(2, [9, 13], 14), D("the box at the front, please", "the brown box at the front"))
E(3, P, "location:ordinal",
  "I'd like the second pouch from the right, please. That's the paprika, if I remember.",
  S(1, [4], 15), D("the green basket, please", "the green basket at the front") | Q("just that one"),
  chk="right(L('pouch'), 2)")
E(3, P, "quantity synonym",
  "Canisters into the crate, if you would — the crate's where they belong.",
  S(2, [6, 7, 8], 14), Q("just two, please") | ANY)
E(3, P, "location:comparative",
  "The vinegar further from you — could you take it, please? I can't quite reach.",
  S(1, [10], 17), D("the brown basket at the back on the right", "the one at the back on the right") | Q("just that one"),
  chk="far(L('vinegar'))")

# ----------------------------------------------------------------- pantry_shelf, dataset 4
E(4, P, "echo-replace",
  "Could you move the blue canister for me? I think it's blue; my eyes aren't what they were.",
  S(1, [8], 15),
  O("the green one, on the right", "Not blue? Then the green one, I must have meant.", "the small green one",
    "the green canister") | D("the green basket", "the basket at the front on the right") | Q("just the one"))
E(4, P, "quantity inside",
  "I'd like six red pouches moved, please — I'm making stew for my family on Sunday.",
  S(3, [1, 3, 5], 14), Q("Only three? Then all three.") | D("the box at the front", "the brown box at the front"))
E(4, P, "choice",
  "Could you move the vinegar, please? It's taking up room on the shelf.",
  S(1, [10], 17),
  O("the one on the left", "both brown; the one on the left", "the left one", "the vinegar on the left")
  | D("the brown basket at the back on the right", "the one at the back on the right") | Q("just the one"))
E(4, P, "choice fragment:des quantity",
  "Pouches into the basket, please, when you've a moment.",
  S(2, [1, 2, 3, 4, 5], 15), Q("two, please") | ANY | D("the green basket at the front", "the one at the front"))
E(4, P, "echo-replace",
  "Could you put honey in the bucket, dear? That's how my mother used to keep it.",
  S(1, [9], 14), Q("just the one jar") | D("No bucket? Then the brown box at the front.", "the box at the front on the left"))
E(4, P, "correction",
  "Could you move the white pouch, please? I believe it's the sage.",
  S(1, [2], 15),
  O("the green one, second from the left", "Not white? My mistake — the green pouch.", "the green one",
    "the green pouch") | D("the green basket", "the basket at the front on the right") | Q("just the one"))
E(4, P, "quantity:both size",
  "Could you move both big canisters for me? They're awfully heavy for me these days.",
  S(1, [6], 16),
  Q("Just the one, then.") | O("the big one") | D("the basket at the back on the left", "the one at the back on the left"))
E(4, P, "choice location:middle",
  "The red pouch, please, if you'd be so good.",
  S(1, [3], 16),
  O("the one in the middle", "red, the middle one", "the middle one", "the red pouch in the middle")
  | D("the brown basket at the back on the left", "the one at the back on the left") | Q("just the one"),
  chk="mid(L('pouch', 'red'))")
E(4, P, "quantity inside",
  "White canisters into the green box, please, when you have a moment.",
  S(2, [6, 7], 14), Q("both of them") | D("Green? Then I mean the brown box.", "the box at the front on the left"))
E(4, P, "correction polysemy:orange",
  "Could you move the yellow pouch for me? I'm nearly sure it's yellow.",
  S(1, [4], 17),
  O("the orange pouch, second from the right", "Yellow? No, dear — orange, the orange one.", "the orange one",
    "the orange pouch") | D("the brown basket at the back on the right", "the one at the back on the right")
  | Q("just the one"))

# ----------------------------------------------------------------- art_class, dataset 1
E(1, A, "reason",
  "Good morning. The children have finished painting, so could you perhaps put the red paint pot into the front tray?",
  S(1, [4], 16), cto="front(C('tray'))")
E(1, A, "size reason",
  "Could you put the big brush into the bucket, please? It needs a good soak.",
  S(1, [5], 18))
E(1, A, "quantity:both",
  "Would you kindly put both blue pots in the tray at the back?",
  S(2, [1, 3], 17), Q("both of them"), cto="back(C('tray'))")
E(1, A, "location:middle location:row",
  "Could you put the pastel in the middle of the row into the yellow box, please?",
  S(1, [11], 19), chk="mid(L('pastel'))")
E(1, A, "location:middle reason",
  "Could you put the middle one of the pink pastels in the yellow box, please? The children call it the bubblegum one.",
  S(1, [10], 19), chk="mid(L('pastel', 'pink'))")
E(1, A, "polysemy:orange reason",
  "The orange stencil, please — could you put it in the back tray? The little ones want it again tomorrow.",
  S(1, [15], 17))
E(1, A, "quantity inside",
  "Could you put one of the pink pastels in the front tray? Any of them, really.",
  S(1, [9, 10, 12], 16), ANY | Q("just the one"))
E(1, A, "question-first",
  "Is that the yellow roller over there? Would you put it in the bucket for me.",
  S(1, [8], 18))
E(1, A, "location:superlative",
  "Could you put the pot on the far right into the bucket, if you'd be so kind?",
  S(1, [4], 18), chk="right(L('pot'))")
E(1, A, "location:ordinal",
  "Could you put the second pot from the left into the tray at the front?",
  S(1, [2], 16), chk="left(L('pot'), 2)")
E(1, A, "quantity:all inside reason",
  "Could you put all the brushes on the table into the bucket, please? They all need washing.",
  S(3, [5, 6, 7], 18), Q("all of them on the table"))
E(1, A, "correction",
  "Could you put the blue stencil — oh, it's green, isn't it — into the yellow box?",
  S(1, [14], 19))
E(1, A, "exclusion",
  "Could you put all the pastels except the pink ones into the front tray?",
  S(2, [11, 13], 16), Q("all of them except the pink ones"))
E(1, A, "question:count inside",
  "How many pastels are there in the yellow box?",
  N(1))
E(1, A, "question:where",
  "Where did the children leave the purple pastel?",
  W([13]))
E(1, A, "question:what inside",
  "What's in the bucket, dear? It looks a bit murky.",
  W([20]))
E(1, A, "question:count distractor",
  "I'm all right, thank you — but how many paint pots are there on the table altogether?",
  N(4))

# ----------------------------------------------------------------- art_class, dataset 2
E(2, A, "echo-replace correction",
  "Excuse me, dear — could you put the green pot in the bucket? The lid's gone dry.",
  S(1, [2], 18),
  O("the yellow pot, second from the left", "Not green? Then the yellow one — I always muddle those two.",
    "the yellow one", "the yellow pot"))
E(2, A, "choice",
  "Could you put the blue pot in the yellow box? The children have finished with it.",
  S(1, [1], 19),
  O("the one on the left", "blue — the left one", "the same; the left one", "the blue pot on the left"),
  chk="left(L('pot', 'blue'))")
E(2, A, "choice fragment:des",
  "Would you put the red pot in the white tray, if it's no trouble?",
  S(1, [4], 16), D("the white tray at the front", "the one at the front"), cto="front(C('tray'))")
E(2, A, "quantity inside",
  "Could you put three brown brushes in the bucket? They need rinsing before the paint sets.",
  S(2, [5, 6], 18), Q("Only two? Then those two, please."))
E(2, A, "echo-replace",
  "Could you put the purple pastel into the basket, please? I think that's where they go.",
  S(1, [13], 19), D("No basket? Then the yellow box will do.", "the box at the back on the left"))
E(2, A, "correction",
  "Could you put the white brush in the red bucket, please?",
  S(1, [7], 18), D("Red? No, blue — the blue bucket, sorry.", "the bucket at the front on the left"))
E(2, A, "choice polysemy:orange",
  "Could you put the stencil into the front tray? We'll use it again on Thursday.",
  S(1, [15], 16), O("the one on the right", "the orange one", "the orange one", "the orange stencil"),
  chk="right(L('stencil'))")
E(2, A, "location:middle choice",
  "Could you put the middle pot in the back tray, please?",
  S(1, [2], 17),
  O("the yellow one, second from the left", "the yellow one", "the yellow one", "the yellow pot"),
  chk="left(L('pot'), 2)")
E(2, A, "question:count polysemy:orange",
  "Could you tell me how many orange pastels there are? I promised my granddaughter I'd ask.",
  N(0))
E(2, A, "question:where echo-replace",
  "Where's the green brush, dear?",
  W([7]),
  O("the white brush in the second row", "Not green? Then the white one, I suppose.", "the small white one",
    "the white brush"))
E(2, A, "quantity:both",
  "Could you put both rollers in the bucket, please? They're sticky.",
  S(1, [8], 18), Q("Only one? Then just the one."))
E(2, A, "choice",
  "Would you mind putting the pink pastel in the front tray?",
  S(1, [12], 16),
  O("the one furthest to the right", "pink, the rightmost of the pink ones", "the pink one furthest right",
    "the pink pastel on the right"),
  chk="right(L('pastel', 'pink'))")
E(2, A, "choice size",
  "Could you put the small brush in the yellow box, please? It's for the fine work.",
  S(1, [7], 19), O("the white one, on the right", "the white one", "the small white one", "the white brush"),
  chk="right(L('brush', size='small'))")
E(2, A, "correction",
  "Could you put the yellow roller in the purple box? I'm fairly sure the box is purple.",
  S(1, [8], 19), D("Purple? Oh, it's the yellow box I mean.", "the box at the back on the left"))

# ----------------------------------------------------------------- art_class, dataset 3
E(3, A, "plain",
  "Could you pick up the red paint pot for me, please? My knees aren't good for bending.",
  S(1, [4], 17), D("the tray at the back", "the white tray at the back") | Q("just the one"))
E(3, A, "quantity inside",
  "I'd like some pink pastels in the yellow box, if that's not too much to ask.",
  S(2, [9, 10, 12], 19), Q("two, please") | ANY)
E(3, A, "quantity",
  "Could you put the blue ones away? The pots, I mean.",
  S(2, [1, 3], 18), Q("both") | D("the bucket", "the blue bucket at the front"))
E(3, A, "size",
  "The big brush, please — it's dripping on the table.",
  S(1, [5], 16), Q("just the one") | D("the white tray at the front", "the front tray"))
E(3, A, "location:superlative",
  "Could you take the stencil on the left, please? It's getting paint on it.",
  S(1, [14], 19), D("the yellow box, please", "the box at the back on the left") | Q("just the one"),
  chk="left(L('stencil'))")
E(3, A, "quantity",
  "Pastels, please, into the front tray — the children will want them after lunch.",
  S(3, [9, 10, 11, 12, 13], 16), Q("three of them") | ANY)
E(3, A, "conjunction",
  "Would you move the roller and the white brush for me? I'd be ever so grateful.",
  S(2, [7, 8], 17), D("the tray at the back", "the white tray at the back"))
E(3, A, "fragment:obj",
  "Could you put the purple one in the bucket, please? It's the only purple thing on the table.",
  S(1, [13], 18), O("the purple pastel") | Q("just the one"))
E(3, A, "question-first",
  "Is there a blue pastel there? I'd like it moved, if you would.",
  S(1, [11], 18), D("the bucket at the front", "the blue bucket") | Q("just the one"))
E(3, A, "location:superlative",
  "Could you move the pot that's furthest to the left? It's about to tip over.",
  S(1, [1], 17), D("the white tray at the back", "the back tray") | Q("just the one"), chk="left(L('pot'))")
E(3, A, "quantity",
  "Brushes, please, in the back tray, when you have a moment.",
  S(2, [5, 6, 7], 17), Q("two of them") | ANY)
E(3, A, "polysemy:orange",
  "Could you put the orange stencil somewhere tidy? The little ones keep bending it.",
  S(1, [15], 19), D("the yellow box", "the box at the back on the left") | Q("just the one"))

# ----------------------------------------------------------------- art_class, dataset 4
E(4, A, "echo-replace",
  "I'm so sorry to bother you, but could you move the purple pot?",
  S(1, [4], 16),
  O("the red pot on the far right", "Not purple? Then the red one, I expect.", "the red one", "the red pot")
  | D("the front tray", "the white tray at the front") | Q("just the one"))
E(4, A, "quantity",
  "Could you move five blue pots for me? We're painting the sky today.",
  S(2, [1, 3], 18), Q("just the two, then") | D("the bucket", "the blue bucket"))
E(4, A, "choice size",
  "The brown brush, please — I'd like it out of the way.",
  S(1, [5], 18),
  O("the one on the left, the big one", "brown — the big one", "the big one", "the big brown brush")
  | D("the bucket", "the blue bucket at the front") | Q("just the one"))
E(4, A, "choice fragment:des quantity",
  "Could you put pots in the tray? I'm clearing the table for the next class.",
  S(2, [1, 2, 3, 4], 17), Q("two, please") | ANY | D("the white tray at the back", "the one at the back"))
E(4, A, "choice echo-replace",
  "Could you put the pastel in the bowl, please? I'm sure there was a bowl somewhere.",
  S(1, [11], 16),
  O("the blue one in the middle", "the blue one", "the blue one", "the blue pastel")
  | D("No bowl? Then the front tray.", "the tray at the front"))
E(4, A, "correction",
  "Could you move the green roller? I'm fairly sure it's green.",
  S(1, [8], 18),
  O("the roller in the second row, on the right", "Green? Goodness, no, it's yellow.", "the yellow one",
    "the yellow roller") | D("the bucket", "the blue bucket") | Q("just the one"))
E(4, A, "quantity",
  "Could you move all three stencils, dear? The children are done with them.",
  S(2, [14, 15], 19), Q("both, then") | D("the yellow box", "the box at the back on the left"))
E(4, A, "choice fragment:des quantity inside",
  "Pink pastels into the white tray, please — they're the ones the girls like.",
  S(3, [9, 10, 12], 16), Q("all three of them") | D("the front tray", "the one at the front"))
E(4, A, "location:middle choice",
  "The middle blue pot, please, if you can manage it.",
  S(1, [3], 16),
  O("the one on the right", "blue — the right one", "the right one", "the blue pot on the right")
  | D("the tray at the front", "the front tray") | Q("just the one"),
  chk="right(L('pot', 'blue'))")
E(4, A, "choice size inside",
  "Could you move the small brush? I'm worried someone will sit on it.",
  S(1, [6], 18),
  O("the one on the left", "the brown one", "the small brown one", "the small brown brush")
  | D("the bucket at the front", "the blue bucket") | Q("just the one"),
  chk="left(L('brush', size='small'))")
E(4, A, "quantity correction",
  "Stencils into the green box, please, if it's no trouble.",
  S(1, [14, 15], 19), Q("just one") | ANY | D("Green? I mean the yellow box.", "the box at the back on the left"))
