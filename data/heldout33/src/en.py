"""English episodes, typed by hand. Persona: in a hurry on a phone; lowercase, pls/thx/u/n,
'2' for 'to' only where natural, a misspelt ordinary word in about one utterance in four."""
from common import A, D, L, O, P, Q, R, S, Table, cnt, objs, sort

E = Table("en")

# ---------------------------------------------------------------- pharmacy_counter
# 1-5 blisters silver/blue/silver/green/silver; 6 big white cream, 7 small white, 8 small pink;
# 9 blue sanitizer; 10,11 brown tinctures, 12 green; 13 black sling; 14 blue pill, 15 white pill.
# 16 pink basket (front left); 17 blue tray front right; 18 blue tray back right;
# 19 white bin back left holding 20 (silver blister) and 21 (small white cream).

# d1
E(1, P, "pls put the pink cream in the pink basket", {}, sort(1, [8], 16), "plain")
E(1, P, "grab the big white cream n drop it in the bin thanx", {}, sort(1, [6], 19), "size typo")
E(1, P, "move the sling 2 the front tray", Q("just the 1"), sort(1, [13], 17), "two-for-to",
  [("des", "front", 1, dict(name="tray"))])
E(1, P, "put all 3 silver blisters in the tray at the back", Q("all 3"), sort(3, [1, 3, 5], 18),
  "quantity inside", [("set", dict(name="blister", color="silver")), ("des", "back", 1, dict(name="tray"))])
E(1, P, "the blister in the midle of the front row goes in the pink basket pls", {}, sort(1, [3], 16),
  "location:middle location:row typo", [("obj", "middle", 1, dict(row=1))])
E(1, P, "both brown tinctures inot the back tray", {}, sort(2, [10, 11], 18), "quantity:both typo")
E(1, P, "put the small white cream in the front tray", {}, sort(1, [7], 17), "size inside",
  [("set", dict(name="cream", color="white", size="small"))])
E(1, P, "a silver blister to the pink basket pls", O("any of em is fine"), sort(1, [1, 3, 5], 16),
  "quantity inside", [("set", dict(name="blister", color="silver"))])
E(1, P, "blue pill n white pill both in the bin thx", {}, sort(2, [14, 15], 19), "conjunction")
E(1, P, "pls moev the sanitizer into the tray nearest u", {}, sort(1, [9], 17), "location:superlative typo",
  [("des", "near", 1, dict(name="tray"))])
E(1, P, "how many silver blisters r on the counter", {}, cnt(3), "question:count inside")
E(1, P, "whats in the bin", {}, objs([20, 21]), "question:what inside")
E(1, P, "where r the wite creams", {}, objs([6, 7, 21]), "question:where inside typo",
  [("all", dict(name="cream", color="white"))])
E(1, P, "leftmost blister into the far tray pls", {}, sort(1, [1], 18), "location:superlative",
  [("obj", "left", 1, dict(name="blister")), ("des", "back", 1, dict(name="tray"))])
E(1, P, "put the blister closest 2 u in the bin", Q("just 1"), sort(1, [3], 19),
  "location:superlative two-for-to", [("obj", "near", 1, dict(name="blister"))])
E(1, P, "teh second tincture from the left, put it in the front tray", {}, sort(1, [11], 17),
  "location:ordinal typo", [("obj", "left", 2, dict(name="tincture"))])
E(1, P, "every blister exept the silver ones in the front tray", Q("just those 2"), sort(2, [2, 4], 17),
  "exclusion typo")

# d2
E(2, P, "put the purpel cream in the pink basket", O("no purple? ok the pink one then"), sort(1, [8], 16),
  "echo-replace typo")
E(2, P, "put 4 silver blisters in the bin", Q("oh only 3? ok 3 then"), sort(3, [1, 3, 5], 19),
  "quantity echo-replace inside")
E(2, P, "the white cream into the frnt tray pls", O("the big one"), sort(1, [6], 17), "choice size typo")
E(2, P, "move the sling 2 the blue tray", A(D("the back one"), Q("just the sling")), sort(1, [13], 18),
  "choice fragment:des two-for-to")
E(2, P, "put the gren pill in the bin", O("no green? ok the white one"), sort(1, [15], 19), "echo-replace typo")
E(2, P, "pink cream into the bucket pls", D("no bucket? the pink basket then"), sort(1, [8], 16),
  "echo-replace")
E(2, P, "put the middel brown tincture in the front tray", O("the left one"), sort(1, [10], 17),
  "location:middle choice typo")
E(2, P, "put the blister on the far rigth in the green tray", D("srry, the blue tray in front"),
  sort(1, [5], 17), "location:superlative typo correction", [("obj", "right", 1, dict(name="blister"))])
E(2, P, "the blue one goes in the bin", O("the pill"), sort(1, [14], 19), "choice fragment:obj")
E(2, P, "how many green blisters r in teh bin", {}, cnt(0), "question:count inside typo")
E(2, P, "where is the red pill", O("oh teh blue one i mean"), objs([14]), "question:where correction typo")
E(2, P, "put 3 pills in the bakc tray", Q("just the 2 then"), sort(2, [14, 15], 18), "quantity echo-replace typo")
E(2, P, "move the smal cream to the bin", O("the pink one"), sort(1, [8], 19), "choice size inside typo")
E(2, P, "put the silver blister in the basket, no wait the front tray", O("the one in the middle"),
  sort(1, [3], 17), "choice correction location:middle inside",
  [("obj", "middle", 1, dict(name="blister", color="silver"))])
E(2, P, "put the blisters in the box", D("oh no box. the pink basket then"), sort(5, [1, 2, 3, 4, 5], 16),
  "echo-replace inside")
E(2, P, "put the white one in the back  tray", O("the pill"), sort(1, [15], 18), "choice fragment:obj")
E(2, P, "put the black sling in the white tray", D("sorry its the bin thats white, put it there"),
  sort(1, [13], 19), "correction fragment:des")

# d3
E(3, P, "silver blisters in the pink basket pls", Q("all 3"), sort(3, [1, 3, 5], 16), "quantity inside")
E(3, P, "move the sling", D("the back tray"), sort(1, [13], 18), "plain")
E(3, P, "put the big white cream away", D("in the bin"), sort(1, [6], 19), "size")
E(3, P, "i need the pills moved", A(D("2 the front tray"), Q("both")), sort(2, [14, 15], 17), "two-for-to")
E(3, P, "put somthing in the pink basket", A(O("the green blister"), Q("just one")), sort(1, [4], 16),
  "fragment:obj typo")
E(3, P, "tinctures into the bin  thx", Q("all of em"), sort(3, [10, 11, 12], 19), "quantity")
E(3, P, "can u move the pink cream", D("front tray pls"), sort(1, [8], 17), "fragment:des")
E(3, P, "white creams to the back tray", Q("both"), sort(2, [6, 7], 18), "quantity inside",
  [("set", dict(name="cream", color="white"))])
E(3, P, "put a blister somwhere", A(D("the pink basket"), O("any 1 is ok")), sort(1, [1, 2, 3, 4, 5], 16),
  "quantity typo")
E(3, P, "the sanitizer", A(D("into the tray in front"), Q("just the one")), sort(1, [9], 17), "fragment:des")
E(3, P, "grab the blue pill", D("the white bin"), sort(1, [14], 19), "plain")
E(3, P, "creams", A(Q("all of them"), D("the front tray")), sort(3, [6, 7, 8], 17),
  "fragment:obj quantity inside")
E(3, P, "put the midle silver blister away pls", D("back tray"), sort(1, [3], 18),
  "location:middle typo inside", [("obj", "middle", 1, dict(name="blister", color="silver"))])

# d4
E(4, P, "put 5 silver blisters somewere", A(Q("3 then"), D("back tray")), sort(3, [1, 3, 5], 18),
  "quantity inside typo")
E(4, P, "move the white cream", A(O("the small one"), D("pink basket")), sort(1, [7], 16), "choice size inside")
E(4, P, "orange pills pls", A(O("no orange? then the white one"), Q("just 1"), D("the bin")),
  sort(1, [15], 19), "echo-replace")
E(4, P, "brown tinctures in the blue tray", A(Q("both"), D("the one in frnt")), sort(2, [10, 11], 17),
  "quantity choice fragment:des typo")
E(4, P, "the tincture", A(O("the green one"), D("far tray")), sort(1, [12], 18), "choice fragment:obj")
E(4, P, "some silver blisters for the bucket", A(Q("2"), D("the bin instead")), sort(2, [1, 3, 5], 19),
  "quantity echo-replace")
E(4, P, "red tinctures pls", A(O("no red ones? the brown ones then"), Q("both"), D("pink basket")),
  sort(2, [10, 11], 16), "echo-replace")
E(4, P, "grab the blue one", A(O("the sanitizer"), D("the bin")), sort(1, [9], 19), "choice fragment:obj")
E(4, P, "move the small cream pls", A(O("the white 1"), D("tray at the back")), sort(1, [7], 18),
  "choice size inside")
E(4, P, "the big pink cream", A(O("oh its a small one, that pink one"), D("front tray")), sort(1, [8], 17),
  "size correction")
E(4, P, "4 pills", A(Q("oh only 2, both then"), D("the pink basket")), sort(2, [14, 15], 16),
  "quantity echo-replace")

# ---------------------------------------------------------------- railway_layout
# 1-4 wagons red/green/red/red; 5 big black loco, 6 small black, 7 small green; 8 red signal;
# 9 yellow figurine, 10 blue, 11 yellow; 12 green tree. 13 red box back left, 14 red box back right;
# 15 green tray front right holding 16 (red wagon) and 17 (blue figurine); 18 grey bin front left.

# d1
E(1, R, "put the green wagon in the grey bin pls", {}, sort(1, [2], 18), "plain")
E(1, R, "big black locomotive into the left box thx", {}, sort(1, [5], 13), "size",
  [("des", "left", 1, dict(name="box"))])
E(1, R, "all the red wagons in the rite box", Q("all of em"), sort(3, [1, 3, 4], 14), "quantity:all inside typo",
  [("set", dict(name="wagon", color="red")), ("des", "right", 1, dict(name="box"))])
E(1, R, "the midle red wagon goes in the bin", {}, sort(1, [3], 18), "location:middle typo inside",
  [("obj", "middle", 1, dict(name="wagon", color="red"))])
E(1, R, "pls put both yellow figurines in the box on teh right", {}, sort(2, [9, 11], 14),
  "quantity:both typo")
E(1, R, "small green locomotive 2 the tray pls", Q("just the 1"), sort(1, [7], 15), "two-for-to size")
E(1, R, "the blue figurine into the left box", {}, sort(1, [10], 13), "inside",
  [("set", dict(name="figurine", color="blue"))])
E(1, R, "move the tree n the signal into  the grey bin", {}, sort(2, [12, 8], 18), "conjunction")
E(1, R, "wats in the green tray", {}, objs([16, 17]), "question:what inside typo")
E(1, R, "how many figurines r on the tabel", {}, cnt(3), "question:count inside typo")
E(1, R, "where r the red wagons", {}, objs([1, 3, 4, 16]), "question:where inside",
  [("all", dict(name="wagon", color="red"))])
E(1, R, "the wagon on the far left into the tray", {}, sort(1, [1], 15), "location:superlative",
  [("obj", "left", 1, dict(name="wagon"))])
E(1, R, "put the smaller black locomotive in the bin", {}, sort(1, [6], 18), "location:comparative size",
  [("obj", "smallest", 1, dict(name="locomotive", color="black"))])
E(1, R, "2nd figurine from the right goes in the left box", {}, sort(1, [10], 13), "location:ordinal",
  [("obj", "right", 2, dict(name="figurine"))])
E(1, R, "evrything in the front row into the right box", Q("all 4"), sort(4, [1, 2, 3, 4], 14),
  "location:row quantity:all typo", [("set", dict(row=1))])
E(1, R, "put the thing on the far right of the back row in the grey bin", {}, sort(1, [12], 18),
  "location:row location:superlative", [("obj", "right", 1, dict(row=3))])
E(1, R, "all the wagons but the green one into the left box", Q("all 3"), sort(3, [1, 3, 4], 13),
  "exclusion inside")

# d2
E(2, R, "put the blue wagon in the bin", O("no blue? the green one then"), sort(1, [2], 18), "echo-replace")
E(2, R, "the red box pls, put the signal in it", D("the one on the left"), sort(1, [8], 13),
  "choice fragment:des")
E(2, R, "put the black locomotive in the tray", O("the big one"), sort(1, [5], 15), "choice size")
E(2, R, "4 yellow figurines into the right box", Q("ok the 2 then"), sort(2, [9, 11], 14), "quantity")
E(2, R, "move the middle wagon 2 the bin", A(O("the green one"), Q("just 1")), sort(1, [2], 18),
  "location:middle choice two-for-to inside")
E(2, R, "put the yellow figurine in the left box", O("the one on the rihgt"), sort(1, [11], 13), "choice typo",
  [("obj", "right", 1, dict(name="figurine", color="yellow"))])
E(2, R, "put the green one in the bin", O("the tree"), sort(1, [12], 18), "choice fragment:obj")
E(2, R, "put the big green locomotive in the right box", O("its the small one, that one"), sort(1, [7], 14),
  "size correction")
E(2, R, "put the red wagons in the blue box", D("sorry the red one on the right"), sort(3, [1, 3, 4], 14),
  "fragment:des correction inside")
E(2, R, "how many blue figurines r in the bin", {}, cnt(0), "question:count")
E(2, R, "where is the white tree", O("the green one i mean"), objs([12]), "question:where correction")
E(2, R, "put the figurine in  the right box", O("the blue one"), sort(1, [10], 14), "choice inside")
E(2, R, "put the small locomotive in the bin, i ment the right box", O("the black one"), sort(1, [6], 14),
  "choice correction size typo")
E(2, R, "put the green locomotive in the yelow box", D("oops red, the left one"), sort(1, [7], 13),
  "correction typo fragment:des")
E(2, R, "both blue figurines in the left box", A(Q("oh just the one on the table then"),
  O("just the one on the table then")), sort(1, [10], 13), "quantity:both inside")
E(2, R, "the black locomotive into the red box", A(O("the small one"), D("the right one")), sort(1, [6], 14),
  "choice size fragment:des")

# d3
E(3, R, "red wagons into the bin", Q("all 3"), sort(3, [1, 3, 4], 18), "quantity inside")
E(3, R, "move the tree", D("the grey bin"), sort(1, [12], 18), "plain")
E(3, R, "the big black locomotive", D("left box"), sort(1, [5], 13), "fragment:des size")
E(3, R, "figurines in the left box pls", Q("all of them"), sort(3, [9, 10, 11], 13), "quantity inside",
  [("set", dict(name="figurine"))])
E(3, R, "put something in the tray", A(O("the signal"), Q("one")), sort(1, [8], 15), "fragment:obj")
E(3, R, "can u tidy the green wagon away", D("into the right box"), sort(1, [2], 14), "plain")
E(3, R, "put a red wagon somewhere", A(D("the grey bin"), O("any")), sort(1, [1, 3, 4], 18),
  "quantity inside")
E(3, R, "the small green locomotive pls", D("the tray"), sort(1, [7], 15), "size")
E(3, R, "yellow figurines, right box", Q("both"), sort(2, [9, 11], 14), "quantity")
E(3, R, "move the signal over", D("the box on the left"), sort(1, [8], 13), "plain")
E(3, R, "take the blue figurine off the table", D("the left box"), sort(1, [10], 13), "inside")
E(3, R, "the wagons", A(Q("all 4"), D("the right box")), sort(4, [1, 2, 3, 4], 14), "fragment:obj inside",
  [("set", dict(name="wagon"))])

# d4
E(4, R, "the yellow figurine", A(O("the left one"), D("the bin")), sort(1, [9], 18), "choice")
E(4, R, "purple wagons pls", A(O("no purple? then the green 1"), Q("just 1"), D("right box")),
  sort(1, [2], 14), "echo-replace")
E(4, R, "put 5 red wagons away", A(Q("3 then"), D("left box")), sort(3, [1, 3, 4], 13), "quantity inside")
E(4, R, "the black locomotive", A(O("the small one"), D("the red box on the right")), sort(1, [6], 14),
  "choice size")
E(4, R, "the green one", A(O("the wagon"), D("the grey bin")), sort(1, [2], 18), "choice fragment:obj")
E(4, R, "figurines to the bucket", A(Q("all 3"), D("the tray then")), sort(3, [9, 10, 11], 15),
  "quantity echo-replace inside")
E(4, R, "the middle yelow figurine", A(O("the right one"), D("left box")), sort(1, [11], 13),
  "location:middle choice typo")
E(4, R, "move the small locomotive", A(O("the green 1"), D("the tray")), sort(1, [7], 15), "choice size")
E(4, R, "both red signals pls", A(Q("oh only 1, that one then"), D("left box")), sort(1, [8], 13),
  "quantity:both")
E(4, R, "the white figurine", A(O("the blue one then"), D("the right box")), sort(1, [10], 14),
  "echo-replace inside")

# ---------------------------------------------------------------- seed_bench
# 1-5 tags white/yellow/white/white/yellow; 6 big brown pellet, 7 small brown, 8 small black;
# 9 green sapling; 10 green mister, 11 white mister; 12 white cloche.
# 13 black tray front left, 14 black tray back left; 15 white basket front right;
# 16 green bucket back right holding 17 (small brown pellet) and 18 (white tag).

# d1
E(1, S, "put the sapling in the green bucket  pls", {}, sort(1, [9], 16), "plain")
E(1, S, "both yellow tags in the fornt tray", {}, sort(2, [2, 5], 13), "quantity:both typo",
  [("set", dict(name="tag", color="yellow")), ("des", "front", 1, dict(name="tray"))])
E(1, S, "the big pellet gos in the tray at the back", {}, sort(1, [6], 14), "size typo",
  [("set", dict(name="pellet", size="big"))])
E(1, S, "the white tag in the midle, put it in the basket", {}, sort(1, [3], 15),
  "location:middle typo inside", [("obj", "middle", 1, dict(name="tag", color="white"))])
E(1, S, "all the white tags into the back tray", Q("all 3"), sort(3, [1, 3, 4], 14), "quantity:all inside",
  [("set", dict(name="tag", color="white"))])
E(1, S, "black pellet n green mister in teh white basket", {}, sort(2, [8, 10], 15), "conjunction typo")
E(1, S, "a yellow tag 2 the bucket pls", A(Q("just 1"), O("either")), sort(1, [2, 5], 16),
  "quantity two-for-to")
E(1, S, "how many pellets r their on the table", {}, cnt(3), "question:count inside typo")
E(1, S, "where r the small brown pellets", {}, objs([7, 17]), "question:where inside size",
  [("all", dict(name="pellet", color="brown", size="small"))])
E(1, S, "the tag nearest u in the front tray", {}, sort(1, [3], 13), "location:superlative",
  [("obj", "near", 1, dict(name="tag"))])
E(1, S, "put the 2nd tag from the left in the bucket", {}, sort(1, [2], 16), "location:ordinal",
  [("obj", "left", 2, dict(name="tag"))])
E(1, S, "smaller brown pellet into the back tray", {}, sort(1, [7], 14), "location:comparative size",
  [("obj", "smallest", 1, dict(name="pellet", color="brown"))])
E(1, S, "the tag on the far right, in the front tray pls", {}, sort(1, [5], 13), "location:superlative",
  [("obj", "right", 1, dict(name="tag"))])
E(1, S, "all tags except the yellow ones into the bucket", Q("the 3 white ones"), sort(3, [1, 3, 4], 16),
  "exclusion inside")
E(1, S, "whats on the table rn", {}, objs(list(range(1, 13))), "question:what inside")
E(1, S, "put the black pellet in the tray in front, thx so much", {}, sort(1, [8], 13), "polite")

# d2
E(2, S, "put the red tag in the basket", O("no red? yellow then, the left one"), sort(1, [2], 15),
  "echo-replace", [("obj", "left", 1, dict(name="tag", color="yellow"))])
E(2, S, "the black tray pls, put the sapling in it", D("the one at the back"), sort(1, [9], 14),
  "choice fragment:des")
E(2, S, "move 4 white tags too the bucket", Q("3 then"), sort(3, [1, 3, 4], 16), "quantity inside typo")
E(2, S, "put the brown pellet in the basket", O("the big one"), sort(1, [6], 15), "choice size inside")
E(2, S, "put the mister in the front tray", O("the green one"), sort(1, [10], 13), "choice")
E(2, S, "the cloche into the box", D("oh, the white basket then"), sort(1, [12], 15), "echo-replace")
E(2, S, "put the white one in the bucket", O("the cloche"), sort(1, [12], 16), "choice fragment:obj")
E(2, S, "put the middle yellow tag in the back tray", O("the one on the right"), sort(1, [5], 14),
  "location:middle choice")
E(2, S, "put the big black pellet in the white basket", O("the small one then, its the only black one"),
  sort(1, [8], 15), "size correction")
E(2, S, "put the tags in the blue bucket", D("oh its green, that one"), sort(5, [1, 2, 3, 4, 5], 16),
  "fragment:des correction inside")
E(2, S, "where is the orange mister", O("the green one sorry"), objs([10]), "question:where correction")
E(2, S, "put the green one in the back tray", O("the mister"), sort(1, [10], 14), "choice fragment:obj")
E(2, S, "put the white tag in the basket... no, the front tray", O("the one on the far left"),
  sort(1, [1], 13), "choice correction inside", [("obj", "left", 1, dict(name="tag", color="white"))])
E(2, S, "put the black pellet n the brown one in the basket", O("the smaller one"), sort(2, [8, 7], 15),
  "conjunction choice size")
E(2, S, "6 tags in the tray", A(Q("5 then"), D("the back one")), sort(5, [1, 2, 3, 4, 5], 14),
  "quantity choice fragment:des inside")

# d3
E(3, S, "white tags in the bucket", Q("all of them"), sort(3, [1, 3, 4], 16), "quantity inside")
E(3, S, "move the sapling", D("the white basket"), sort(1, [9], 15), "plain")
E(3, S, "the black pellet", D("the back tray"), sort(1, [8], 14), "fragment:des")
E(3, S, "yellow tags pls", A(Q("both"), D("the frnt tray")), sort(2, [2, 5], 13), "quantity typo")
E(3, S, "put something in the bucket", A(O("the big pellet"), Q("one")), sort(1, [6], 16), "fragment:obj size")
E(3, S, "misters  to the basket", Q("both"), sort(2, [10, 11], 15), "quantity")
E(3, S, "pls put away the cloche", D("back tray"), sort(1, [12], 14), "plain")
E(3, S, "grab a tag", A(D("the bucket"), O("any")), sort(1, [1, 2, 3, 4, 5], 16), "quantity inside")
E(3, S, "the smaller brown pellet", D("in the basket"), sort(1, [7], 15), "location:comparative size inside")
E(3, S, "pellets into the back tray", Q("all 3"), sort(3, [6, 7, 8], 14), "quantity inside",
  [("set", dict(name="pellet"))])
E(3, S, "the green mister pls", D("the green one"), sort(1, [10], 16), "fragment:des")
E(3, S, "can u clear the front row", A(D("the bucket"), Q("all 5")), sort(5, [1, 2, 3, 4, 5], 16),
  "location:row quantity:all", [("set", dict(row=1))])

# d4
E(4, S, "the white tag", A(O("the middle one"), D("white basket")), sort(1, [3], 15),
  "choice location:middle inside", [("obj", "middle", 1, dict(name="tag", color="white"))])
E(4, S, "pink tags", A(O("no pink? yellow ones then"), Q("both"), D("bucket")), sort(2, [2, 5], 16),
  "echo-replace")
E(4, S, "6 tags", A(Q("5 then"), D("the back tray")), sort(5, [1, 2, 3, 4, 5], 14), "quantity inside")
E(4, S, "the brown pellet", A(O("the smal one"), D("the front tray")), sort(1, [7], 13), "choice size inside typo")
E(4, S, "the mister", A(O("the white one"), D("the basket")), sort(1, [11], 15), "choice")
E(4, S, "put the purple pellet somewhere", A(O("no purple? then the black one"), D("the bucket")),
  sort(1, [8], 16), "echo-replace")
E(4, S, "put 3 saplings away", A(Q("just the 1 then"), D("front tray")), sort(1, [9], 13), "quantity")
E(4, S, "that green one", A(O("the sapling"), D("the basket")), sort(1, [9], 15), "choice fragment:obj")
E(4, S, "the yellow tag", A(O("the one on the left"), D("back tray")), sort(1, [2], 14), "choice",
  [("obj", "left", 1, dict(name="tag", color="yellow"))])
E(4, S, "the red cloche", A(O("white, theres only 1"), D("front tray")), sort(1, [12], 13), "correction")

ROWS = E.rows
