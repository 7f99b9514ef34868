# English episodes of blind set 36, typed by hand.  E(dataset, scene, kinds, say, expect, answers...)
# obj= fills Obj_location/Obj_color/Obj_size/Obj_name, des= fills Des_name/Des_location.
# chk= is re-derived by tools/build.py: ("lr", name, filt, k) k-th from the left (negative: from
# the right), ("mid", name, filt), ("near", name, filt), ("fb", name, filt, k) k-th from the front.
from tab import E, S, N, W

M = "minibar_trolley"
# loose: soda 1 red .26 / 2 red .12 / 3 silver -.02 / 4 red -.16 / 5 green -.30 (front row)
#        beer 6 big brown / 7 small brown / 8 small green, chocolate 9 brown / 10 white (row 2)
#        wine 11 red / 12 white, cracker 13 / 14 yellow (row 3)
# containers: 15 red box front left, 16 black basket front right, 17 black basket back right,
#        18 white bin back left.  inside: 19 green soda, 20 brown chocolate (box 15), 21 small brown beer (17)

# ---- d1
E(1, M, "plain polite l2:article", "Put the silver soda in red box please.", S(1, [3], 15))
E(1, M, "plain size l2:article", "Take big beer, put inside the basket in front.", S(1, [6], 16))
E(1, M, "quantity l2:plural", "two yellow cracker go to white bin", S(2, [13, 14], 18), qty="both of them")
E(1, M, "location:middle", "From the red sodas take the middle one and put to the back basket.",
  S(1, [2], 17), chk=("mid", "soda", {"color": "red"}))
E(1, M, "quantity:all l2:plural", "Put all red soda into basket at the back.", S(3, [1, 2, 4], 17),
  qty="all, three")
E(1, M, "location:superlative l2:prep", "The soda at most right side, throw in the bin.", S(1, [5], 18),
  chk=("lr", "soda", {}, -1))
E(1, M, "location:ordinal l2:order", "Second soda from left put in red box.", S(1, [2], 15),
  chk=("lr", "soda", {}, 2))
E(1, M, "location:superlative l2:literal", "The soda more near to you, put to the front basket.",
  S(1, [3], 16), chk=("near", "soda", {}))
E(1, M, "question:count l2:plural", "How many red soda are on the trolley?", N(3))
E(1, M, "question:what inside", "What is inside the red box?", W([19, 20]))
E(1, M, "question:where", "Where is the white wine?", W([12]))
E(1, M, "correction inside l2:article", "Put green soda in the red basket, sorry, in the red box.",
  S(1, [5], 15))
E(1, M, "exclusion l2:plural", "All soda except the red ones put in red box.", S(2, [3, 5], 15),
  qty="the two not red")
E(1, M, "conjunction", "Put the silver soda and the green beer into the bin.", S(2, [3, 8], 18))
E(1, M, "question:where inside", "Where are the green sodas?", W([5, 19]))
E(1, M, "question:count inside l2:article", "How many beer is in back basket?", N(1))

# ---- d2
E(2, M, "echo-replace", "Put the blue soda in red box.", S(1, [3], 15),
  obj="ah, no blue one? then the silver soda")
E(2, M, "choice location:superlative", "Put the red soda in the bin.", S(1, [1], 18),
  chk=("lr", "soda", {"color": "red"}, 1),
  loc="the one most left side", col="the red one, most left", size="the red soda most left",
  name="the red soda on the most left")
E(2, M, "quantity l2:plural", "Put four red soda in the front basket.", S(3, [1, 2, 4], 16),
  qty="ok then three only, all the red one")
E(2, M, "size", "Put the big green beer to red box.", S(1, [8], 15),
  obj="sorry, is the small one, the green beer")
E(2, M, "echo-replace l2:article", "Put white chocolate in the tray.", S(1, [10], 18),
  des="no tray? ok then the white bin")
E(2, M, "choice", "Put the crackers into the black basket.", S(2, [13, 14], 17),
  des="the one at back side", qty="both of them")
E(2, M, "echo-replace", "Take the juice and put in the red box.", S(1, [12], 15),
  obj="no juice? then the white wine")
E(2, M, "correction", "Put the red wine into the green basket.", S(1, [11], 16),
  des="sorry not green, the black one in the front")
E(2, M, "location:middle choice", "Middle chocolate put to the bin.", S(1, [9], 18),
  obj="the brown chocolate")
E(2, M, "question:count l2:order", "How many blue chocolate have?", N(0))
E(2, M, "question:where correction", "Where is the black soda?", W([3]),
  obj="sorry, I mean the silver soda")
E(2, M, "choice fragment:obj", "Put the white one inside the red box.", S(1, [10], 15),
  obj="the white chocolate", name="the chocolate, white one")
E(2, M, "choice location:superlative", "Put the cracker in the bin.", S(1, [13], 18),
  chk=("lr", "cracker", {}, 1), obj="the left one, cracker more on left")
E(2, M, "choice size inside", "Put the brown beer into the red box.", S(1, [6], 15),
  obj="the big one, big brown beer")
E(2, M, "echo-replace location:superlative polysemy:orange", "Put the orange soda in the front basket.",
  S(1, [4], 16), chk=("lr", "soda", {"color": "red"}, -1),
  obj="no orange? take red one, the red soda most right")

# ---- d3
E(3, M, "plain quantity", "I want red soda.", S(2, [1, 2, 4], 16), qty="two", des="the front basket")
E(3, M, "fragment:des size", "Take the big beer.", S(1, [6], 18), des="put on the white bin")
E(3, M, "quantity l2:prep", "Crackers to the back basket.", S(2, [13, 14], 17), qty="all two")
E(3, M, "fragment:obj l2:article", "The silver one, put in box.", S(1, [3], 15),
  obj="the silver soda", name="soda")
E(3, M, "polite l2:article", "Move white wine please.", S(1, [12], 18), des="into bin", qty="just one")
E(3, M, "location:row quantity", "Sodas from the front row put in the red box.", S(5, [1, 2, 3, 4, 5], 15),
  qty="all five")
E(3, M, "quantity", "The chocolates, move them.", S(2, [9, 10], 17), des="the back basket", qty="both")
E(3, M, "fragment:obj l2:order", "Wine, the red.", S(1, [11], 15), des="the red box", qty="one")
E(3, M, "l2:order l2:prep", "Take out the chocolate white from trolley.", S(1, [10], 16),
  des="go to the front basket", qty="one")
E(3, M, "location:ordinal", "The soda from right, second one.", S(1, [4], 17),
  chk=("lr", "soda", {}, -2), des="put to the back basket")
E(3, M, "location:row quantity", "Red things from the front row, put in the bin.", S(3, [1, 2, 4], 18),
  qty="all three", name="the sodas, red ones")
E(3, M, "quantity fragment:obj", "Yellow crackers, one only.", S(1, [13, 14], 15), des="red box",
  obj="any one also can")
E(3, M, "fragment:obj inside l2:article", "Small brown beer.", S(1, [7], 18), des="to the bin",
  qty="one")
E(3, M, "correction location:superlative", "The soda in middle of red ones... ehh no, the most left one.",
  S(1, [1], 16), chk=("lr", "soda", {"color": "red"}, 1), des="the front basket")

# ---- d4
E(4, M, "echo-replace quantity", "I want blue sodas.", S(2, [1, 2, 4], 17),
  obj="no blue ah? then red sodas", qty="two", des="the back basket")
E(4, M, "choice size", "Take the small beer.", S(1, [7], 18), chk=("lr", "beer", {"size": "small"}, 1),
  loc="the left one", col="the brown one", size="small brown one", name="the small brown beer",
  des="white bin")
E(4, M, "quantity l2:plural", "Put five crackers.", S(2, [13, 14], 15), qty="ok, two", des="in red box")
E(4, M, "correction", "Take the pink chocolate.", S(1, [9], 17), obj="sorry, the brown one",
  des="the basket at the back")
E(4, M, "echo-replace quantity", "Beers to the tray.", S(3, [6, 7, 8], 18), qty="all three",
  des="no tray ah, then the bin")
E(4, M, "location:middle choice", "The middle chocolate.", S(1, [10], 15), obj="the white one",
  name="white chocolate", des="red box")
E(4, M, "quantity fragment:obj l2:plural", "Three wine.", S(2, [11, 12], 16), qty="two only",
  des="front basket")
E(4, M, "choice fragment:obj", "The red one.", S(1, [11], 17), obj="the red wine", name="the wine",
  des="the back basket")
E(4, M, "choice inside quantity", "Green sodas, put in the black basket.", S(1, [5], 16),
  qty="one only", des="the front one")
E(4, M, "echo-replace", "I want the purple wine.", S(1, [12], 18), obj="no purple? ok the white one",
  name="the white wine", des="the bin")
E(4, M, "correction quantity", "Crackers, in the green basket.", S(2, [13, 14], 17), qty="both",
  des="the black one at back")

B = "sample_bench"
# loose: stopper 1 black .25 / 2 red .11 / 3 black -.03 / 4 black -.17 (front row)
#        crucible 5 big white / 6 small white / 7 small grey, pestle 8 white (row 2)
#        cassette 9 blue / 10 pink / 11 blue, stirrer 12 silver (row 3)
# containers: 13 white box front left, 14 white box front right, 15 silver tray back, 16 yellow bin back left
# inside: 17 pink cassette, 18 black stopper (tray 15)

# ---- d1
E(1, B, "plain", "Put the red stopper in the tray.", S(1, [2], 15))
E(1, B, "quantity:all inside l2:order", "Black stoppers all go to the yellow bin.", S(3, [1, 3, 4], 16),
  qty="all three")
E(1, B, "size", "Take the big crucible and put in left box.", S(1, [5], 13))
E(1, B, "location:middle l2:prep", "Middle black stopper, put on the tray.", S(1, [3], 15),
  chk=("mid", "stopper", {"color": "black"}))
E(1, B, "inside l2:order", "Put the cassette pink into the box on right side.", S(1, [10], 14))
E(1, B, "quantity:both l2:plural", "Both blue cassette put in the yellow bin.", S(2, [9, 11], 16))
E(1, B, "question:count inside l2:plural", "How many black stopper on the bench?", N(3))
E(1, B, "question:what inside", "What is on the silver tray?", W([17, 18]))
E(1, B, "question:where", "Where is the stirrer?", W([12]))
E(1, B, "location:superlative", "The stopper closest to you, put in the right box.", S(1, [3], 14),
  chk=("near", "stopper", {}))
E(1, B, "location:ordinal", "Third stopper counting from right side, put in left box.", S(1, [2], 13),
  chk=("lr", "stopper", {}, -3))
E(1, B, "exclusion inside", "Every cassette on the bench except the pink one, put in tray.",
  S(2, [9, 11], 15), qty="the two blue")
E(1, B, "conjunction location:superlative", "Put the leftmost stopper and the white pestle into the yellow bin.",
  S(2, [1, 8], 16))
E(1, B, "correction size", "Small white crucible put on right box, no wait, the left box.", S(1, [6], 13))
E(1, B, "question:count l2:order", "How many cassette blue is there?", N(2))
E(1, B, "question:what location:row", "What things are in the front row?", W([1, 2, 3, 4]))

# ---- d2
E(2, B, "echo-replace", "Put the green stopper in tray.", S(1, [2], 15),
  obj="no green? ok the red stopper")
E(2, B, "choice location:superlative", "Put the black stopper in the yellow bin.", S(1, [4], 16),
  chk=("lr", "stopper", {"color": "black"}, -1), obj="the black one most right side")
E(2, B, "quantity inside", "Put five black stoppers into left box.", S(3, [1, 3, 4], 13),
  qty="ok, three then")
E(2, B, "choice", "Put the pestle in the white box.", S(1, [8], 13), des="the box on left side")
E(2, B, "echo-replace", "Put stirrer into the basket.", S(1, [12], 15),
  des="no basket? ok the silver tray")
E(2, B, "choice size", "Put the white crucible in the right box.", S(1, [5], 14),
  obj="the big one", loc="the big one at left", col="white big one")
E(2, B, "location:middle choice", "Put the middle stopper in the tray.", S(1, [2], 15),
  obj="the red one", name="the red stopper")
E(2, B, "question:count l2:order", "How many red crucible got?", N(0))
E(2, B, "question:where correction polysemy:orange", "Where is the orange stirrer?", W([12]),
  obj="sorry, the silver stirrer")
E(2, B, "correction fragment:obj", "Put the silver one into the yellow box.", S(1, [12], 16),
  des="sorry not box, the yellow bin", name="the stirrer")
E(2, B, "choice location:superlative", "Put the cassette in the left box.", S(1, [9], 13),
  chk=("lr", "cassette", {}, 1), obj="the one at most left, blue")
E(2, B, "correction", "Put the grey pestle in right box.", S(1, [8], 14), obj="ah no, pestle is white one")
E(2, B, "correction size quantity", "Put the small crucibles into the green tray.", S(2, [6, 7], 15),
  des="not green, the silver tray", qty="both")
E(2, B, "location:middle choice", "Put the middle cassette blue into the tray.", S(1, [9], 15),
  chk=("lr", "cassette", {"color": "blue"}, 1), obj="the left one of the blue")
E(2, B, "choice l2:prep", "The stirrer, move it to box.", S(1, [12], 14), des="right box")

# ---- d3
E(3, B, "plain quantity", "I want black stoppers.", S(3, [1, 3, 4], 16), qty="three", des="the yellow bin")
E(3, B, "polite fragment:obj", "Red stopper please.", S(1, [2], 13), des="the box at left", qty="one")
E(3, B, "location:row quantity", "Crucibles in the row two, move.", S(3, [5, 6, 7], 15), qty="all three",
  des="the tray")
E(3, B, "fragment:obj inside", "The pink one, put in the right box.", S(1, [10], 14),
  obj="the pink cassette", name="the cassette")
E(3, B, "size quantity", "Small crucibles to the left box.", S(2, [6, 7], 13), qty="both")
E(3, B, "size", "Take the big crucible.", S(1, [5], 15), des="put in the tray")
E(3, B, "fragment:obj quantity", "Blue cassettes.", S(2, [9, 11], 14), qty="two, both",
  des="right box")
E(3, B, "location:superlative", "The stopper at the left end.", S(1, [1], 15),
  chk=("lr", "stopper", {}, 1), des="the tray")
E(3, B, "fragment:obj", "Grey one.", S(1, [7], 13), obj="the grey crucible", name="crucible",
  des="left box", qty="one")
E(3, B, "location:row quantity", "Stoppers from front row, black ones.", S(3, [1, 3, 4], 16), qty="all",
  des="the bin")
E(3, B, "location:row quantity", "White things from second row.", S(3, [5, 6, 8], 15),
  qty="all three", name="everything white, crucible and pestle", des="the tray")
E(3, B, "quantity inside", "Cassettes.", S(3, [9, 10, 11], 13), qty="all on the bench, three",
  des="the left box")
E(3, B, "location:ordinal", "Take the stopper second from the left.", S(1, [2], 14),
  chk=("lr", "stopper", {}, 2), des="the right box")

# ---- d4
E(4, B, "echo-replace quantity", "I want purple cassettes.", S(2, [9, 11], 15),
  obj="no purple? then blue cassettes", qty="both", des="the tray")
E(4, B, "choice location:middle", "The black stopper.", S(1, [3], 13),
  chk=("mid", "stopper", {"color": "black"}), obj="the one in middle of the black", des="left box")
E(4, B, "quantity inside", "Six stoppers.", S(4, [1, 2, 3, 4], 16), qty="ok, four, all",
  des="the yellow bin")
E(4, B, "location:middle size", "The middle crucible, the small.", S(1, [6], 14),
  obj="the white small one", des="the box on right")
E(4, B, "echo-replace quantity l2:prep", "Put cassettes to the bowl.", S(3, [9, 10, 11], 15),
  qty="all three", des="no bowl? ok the silver tray")
E(4, B, "choice fragment:obj", "The white one.", S(1, [8], 14), obj="the white pestle", name="the pestle",
  des="right box")
E(4, B, "correction", "Yellow stopper.", S(1, [2], 15), obj="sorry, red one", name="red stopper",
  des="the tray", qty="one")
E(4, B, "choice size", "The crucible.", S(1, [5], 16), obj="the big one", name="the big crucible",
  des="the bin")
E(4, B, "choice quantity", "Blue cassettes, put in the white box.", S(2, [9, 11], 13), qty="both",
  des="the left one")
E(4, B, "quantity l2:plural", "Two pestle.", S(1, [8], 15), qty="only one have, ok one", des="the tray")
E(4, B, "echo-replace", "Black crucibles.", S(1, [7], 13), obj="no black? then the grey one",
  name="grey crucible", qty="one", des="the left box")

C = "cheese_stall"
# loose: gouda 1 red .22 / 2 yellow .07 / 3 red -.08, brie 4 white (front row)
#        cheddar 5 big orange / 6 small orange / 7 small white, brie 8 white (row 2)
#        sourdough 9 brown .20, focaccia 10 yellow, sourdough 11 brown -.19 (row 3)
# containers: 12 white tray front left, 13 green box front right, 14 yellow basket back left,
#        15 yellow basket back right.  inside: 16 small white cheddar, 17 red gouda (tray 12)

# ---- d1
E(1, C, "plain", "Put the yellow gouda in the white tray.", S(1, [2], 12))
E(1, C, "size", "The big cheddar, put into left basket.", S(1, [5], 14))
E(1, C, "polysemy:orange quantity", "Put the orange cheddars to the green box.", S(2, [5, 6], 13),
  qty="both")
E(1, C, "polite l2:article l2:prep", "Focaccia put on right basket please.", S(1, [10], 15), qty="one")
E(1, C, "quantity:both l2:plural", "Both sourdough go to the left basket.", S(2, [9, 11], 14))
E(1, C, "location:comparative", "The brie in front, put in the box.", S(1, [4], 13),
  chk=("fb", "brie", {}, 1))
E(1, C, "location:superlative l2:prep", "Take red gouda from left side to the right basket.", S(1, [1], 15),
  chk=("lr", "gouda", {"color": "red"}, 1))
E(1, C, "question:count inside l2:plural", "How many red gouda on the table?", N(2))
E(1, C, "question:what inside", "What is in the white tray?", W([16, 17]))
E(1, C, "question:where", "Where are the bries?", W([4, 8]))
E(1, C, "quantity", "Put one sourdough in the box.", S(1, [9, 11], 13))
E(1, C, "location:middle l2:prep", "The middle gouda put on the right basket.", S(1, [2], 15),
  chk=("mid", "gouda", {}))
E(1, C, "exclusion location:row", "All cheese in front row except the brie put in left basket.",
  S(3, [1, 2, 3], 14), qty="all three goudas")
E(1, C, "conjunction inside", "Put small white cheddar and the yellow focaccia into the right basket.",
  S(2, [7, 10], 15))
E(1, C, "polysemy:orange size l2:literal", "The orange one more small, put in box.", S(1, [6], 13))
E(1, C, "location:comparative", "Put the brie at the back in the tray.", S(1, [8], 12),
  chk=("fb", "brie", {}, -1))
E(1, C, "question:count", "How many sourdough you have there?", N(2))
E(1, C, "location:row location:middle", "The thing in middle of back row, put to left basket.",
  S(1, [10], 14), chk=("mid", None, {"row": 3}))

# ---- d2
E(2, C, "echo-replace", "Put the blue gouda in the tray.", S(1, [2], 12),
  obj="no blue? ok then the yellow gouda")
E(2, C, "choice location:superlative", "Put the red gouda into the green box.", S(1, [3], 13),
  chk=("lr", "gouda", {"color": "red"}, -1), obj="the right one", col="red one on right side",
  name="the red gouda on right")
E(2, C, "quantity polysemy:orange l2:plural", "Put three orange cheddar to left basket.", S(2, [5, 6], 14),
  qty="two only then")
E(2, C, "size inside", "Put the big white cheddar in tray.", S(1, [7], 12),
  obj="sorry, small one, the white cheddar")
E(2, C, "choice", "Put the focaccia into the yellow basket.", S(1, [10], 14), des="the left one")
E(2, C, "echo-replace location:comparative", "Put the brie in front into the bowl.", S(1, [4], 13),
  des="no bowl? ok the green box")
E(2, C, "choice location:superlative", "The sourdough, put in yellow basket.", S(1, [11], 15),
  chk=("lr", "sourdough", {}, -1), obj="the right one", name="the sourdough on right",
  des="the right basket")
E(2, C, "echo-replace", "Take the baguette to the tray.", S(1, [10], 12),
  obj="no baguette? ok the focaccia then")
E(2, C, "location:middle choice", "Put the middle brie in the box.", S(1, [8], 13), obj="the one at back",
  name="the brie at back")
E(2, C, "question:count l2:plural", "How many yellow brie?", N(0))
E(2, C, "question:where correction polysemy:orange", "Where is the orange focaccia?", W([10]),
  obj="sorry, yellow one, the focaccia")
E(2, C, "quantity inside", "Put five gouda in the green box.", S(3, [1, 2, 3], 13), qty="ok three, all")
E(2, C, "choice fragment:obj", "Put the yellow one in the box.", S(1, [2], 13), obj="the yellow gouda",
  name="the gouda")
E(2, C, "correction inside", "Put the white cheddar in the red basket.", S(1, [7], 14),
  des="sorry, yellow basket, left side")
E(2, C, "polysemy:orange", "Put the orange in the tray.", S(1, [6], 12),
  obj="no, I mean orange cheddar, the small one")
E(2, C, "choice size", "Put the small cheddar to the left basket.", S(1, [6], 14),
  obj="the orange one", loc="the small orange, on left", size="the small orange one")

# ---- d3
E(3, C, "plain quantity inside", "I want red goudas.", S(2, [1, 3], 13), qty="two", des="the green box")
E(3, C, "fragment:des", "Take the focaccia.", S(1, [10], 14), des="put in the basket on left")
E(3, C, "fragment:obj polysemy:orange l2:order", "Cheddars, the orange.", S(2, [5, 6], 12), qty="both",
  des="the white tray")
E(3, C, "fragment:obj quantity", "Sourdoughs.", S(2, [9, 11], 15), qty="two", des="the right basket")
E(3, C, "polite location:comparative l2:order", "The brie at back, please move.", S(1, [8], 13),
  chk=("fb", "brie", {}, -1), des="to green box")
E(3, C, "fragment:obj", "Yellow gouda.", S(1, [2], 15), des="right basket", qty="one")
E(3, C, "inside fragment:obj l2:order", "The white small cheddar.", S(1, [7], 14), des="the left basket")
E(3, C, "location:row quantity", "Things in the front row.", S(4, [1, 2, 3, 4], 15), qty="all four",
  des="the right basket")
E(3, C, "fragment:obj polysemy:orange size", "The big one, orange.", S(1, [5], 12),
  obj="the big orange cheddar", name="cheddar", des="the tray")
E(3, C, "quantity inside", "Put the goudas.", S(3, [1, 2, 3], 13), qty="all three", des="the green box")
E(3, C, "location:superlative l2:order", "Red gouda from the right.", S(1, [3], 12),
  chk=("lr", "gouda", {"color": "red"}, -1), des="the tray", qty="one")
E(3, C, "quantity:both", "Bries, put them.", S(2, [4, 8], 14), qty="both", des="the left basket")
E(3, C, "exclusion inside", "The cheddar which is not orange.", S(1, [7], 15), des="right basket")

# ---- d4
E(4, C, "echo-replace quantity", "I want green goudas.", S(2, [1, 3], 14), obj="no green? ok red ones",
  qty="two", des="left basket")
E(4, C, "choice location:superlative", "The red gouda.", S(1, [1], 13),
  chk=("lr", "gouda", {"color": "red"}, 1), obj="the left one", name="red gouda on left",
  des="green box")
E(4, C, "quantity l2:plural", "Four sourdough.", S(2, [9, 11], 12), qty="two then", des="the tray")
E(4, C, "choice size", "The small cheddar.", S(1, [7], 15), obj="the white one",
  name="the small white cheddar", des="the right basket")
E(4, C, "echo-replace quantity inside l2:prep", "Cheddars to the bowl.", S(3, [5, 6, 7], 13),
  qty="all three", des="no bowl? then green box")
E(4, C, "location:middle choice", "The middle brie.", S(1, [4], 12), obj="the front one",
  name="the brie in front", des="tray")
E(4, C, "correction", "Brown focaccia.", S(1, [10], 13), obj="sorry, it is yellow, the focaccia",
  des="the box", qty="one")
E(4, C, "choice fragment:obj", "Yellow one.", S(1, [10], 14), obj="the focaccia", name="the focaccia",
  des="basket on left")
E(4, C, "echo-replace l2:plural", "Two brie, yellow.", S(2, [4, 8], 14),
  obj="no yellow brie, white ones", qty="two", des="the left basket")
E(4, C, "quantity size", "Three big cheddars.", S(1, [5], 15), qty="ok, one only, the big one",
  des="the right basket")
