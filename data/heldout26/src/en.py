"""English episodes of blind set 26, typed by hand. Users: bench mechanics, aquarium-lab
technicians, game-lab testers: long, exact instructions with rows and columns; terse answers."""
from common import E, S, N, W, O, D, Q

B = "bike_bench"       # 18 bin front left, 19 bin front right, 20 bin back left, 21 black box back right
A = "aquarium_shelf"   # 17 bucket front right, 18 bucket back right, 19 white tray front left, 20 green box back left
G = "game_table"       # 19 brown box front left, 20 brown box front right, 21 white bowl back left, 22 black tray back right

# ---------------------------------------------------------------- bike_bench
# d1
E(1, B, "location:row location:superlative location:compound",
  "From the front row, take the red valve at the far right end and put it into the grey bin at the front right.",
  S(1, [5], 19), chk="s.R(1, s.g(row=1))", tchk="s.R(1, s.cg('bin'))")
E(1, B, "size location:comparative location:row",
  "The smaller of the two black pedals in the second row goes into the black box at the back right.",
  S(1, [7], 21), chk="s.g(name='pedal', color='black', size='small')")
E(1, B, "location:row location:ordinal polite",
  "Second row, third from the left, the silver pedal: into the grey bin at the back left, please.",
  S(1, [8], 20), chk="s.L(3, s.g(row=2))", tchk="s.B(1, s.cg('bin'))")
E(1, B, "quantity:all location:row inside",
  "Move all three silver valves lying in the front row into the front-left bin.",
  S(3, [1, 3, 4], 18), chk="s.g(name='valve', color='silver', row=1)")
E(1, B, "quantity:both size",
  "Both sprockets, the big one and the small one, go into the bin at the back.",
  S(2, [11, 12], 20), ans=Q("Both."), chk="s.g(name='sprocket')")
E(1, B, "conjunction location:row inside",
  "Take the chain and the black grip at the right-hand end of the third row and put them both into the grey bin on the right.",
  S(2, [13, 15], 19), chk="[13, s.R(1, s.g(row=3))]")
E(1, B, "question:count inside", "How many valves are lying on the bench right now?", N(5),
  chk="s.g(name='valve')")
E(1, B, "question:what inside", "What is inside the black box?", W([22, 23]), chk="s.ins(21)")
E(1, B, "question:where plain", "Where is the yellow bell?", W([9]))
E(1, B, "location:middle location:row",
  "The valve in the middle of the front row: put it into the front-left bin.",
  S(1, [3], 18), chk="s.M(s.g(name='valve', row=1))")
E(1, B, "size location:comparative",
  "Of the two small pedals, take the one further to the left and drop it into the bin at the front right.",
  S(1, [7], 19), chk="s.L(1, s.g(name='pedal', size='small'))")
E(1, B, "quantity plain", "One silver valve from the front row, any of the three, into the grey bin at the back left.", S(1, [1, 3, 4], 20),
  ans=O("Any of them, doesn't matter."), chk="s.g(name='valve', color='silver')")
E(1, B, "location:row location:ordinal",
  "Third row, second from the right: the red grip. Place it in the front-left bin.",
  S(1, [14], 18), chk="s.R(2, s.g(row=3))")
E(1, B, "conjunction location:row",
  "Put the saddle and the pump, both in the back row, into the bin at the back left.",
  S(2, [16, 17], 20), chk="s.g(rowb=1)")
E(1, B, "exclusion inside",
  "Every black part lying on the bench, except the pedals, goes into the rear bin.",
  S(4, [2, 13, 15, 16], 20), ans=O("Everything black on the bench except the pedals.") | Q("All four."), chk="[i for i in s.g(color='black') if s.obj[i]['name'] != 'pedal']")
E(1, B, "location:superlative",
  "Take the valve closest to the robot base and put it in the bin on the right.",
  S(1, [3], 19), chk="s.N(s.g(name='valve'))")
E(1, B, "location:superlative location:row",
  "Silver bell, far right of the second row, into the front-right bin.",
  S(1, [10], 19), chk="s.R(1, s.g(row=2))")
E(1, B, "location:ordinal location:row",
  "The black valve, second from the left in the front row, goes into the black box at the back right.",
  S(1, [2], 21), chk="s.L(2, s.g(row=1))")
# d2
E(2, B, "quantity", "From the front row, take the three black valves and put them into the grey bin at the back left.", S(1, [2], 20),
  ans=Q("Only one? Then just that one.") | O("Just the black one."))
E(2, B, "echo-replace", "Take the blue bell off the bench and put it in the front-left bin.",
  S(1, [9], 18),
  ans=O("No blue bell? The yellow one, then.", loc="No blue one? Then the yellow bell in the second row.",
        name="The yellow bell, then."))
E(2, B, "choice size", "Put the black pedal into the bin at the back.", S(1, [7], 20),
  ans=O("The small one.", loc="Second from the left in the second row.", col="The small black one.",
        name="The small black pedal."), chk="s.L(2, s.g(row=2))")
E(2, B, "echo-replace", "Put the red grip into the basket on the right.", S(1, [14], 19),
  ans=D("No basket? Then the grey bin on the right.", loc="The bin on the right, then."))
E(2, B, "choice location:row location:ordinal size", "Place the small silver pedal, second row, third from the left, into the grey bin.", S(1, [8], 20),
  ans=D("The one at the back.", name="The grey bin at the back."), chk="s.L(3, s.g(row=2))")
E(2, B, "choice location:compound location:middle location:row", "Take the black chain from the middle of the third row and put it into the front bin.", S(1, [13], 18),
  ans=D("Front left.", name="The front-left bin."), chk="s.M(s.g(row=3))")
E(2, B, "quantity location:row", "Grab four sprockets from the left end of the third row and put them into the rear bin.", S(2, [11, 12], 20),
  ans=Q("Both, then."))
E(2, B, "correction location:row", "Put the yellow saddle from the back row, the one on the right, into the black box at the back right.", S(1, [17], 21),
  ans=O("No, brown. The brown saddle."), chk="s.R(1, s.g(rowb=1))")
E(2, B, "echo-replace location:row", "Move the red pump from the back row into the rear bin.",
  S(1, [16], 20), ans=O("Not red? Then the black pump."))
E(2, B, "choice fragment:obj location:row", "Put the grip from the third row into the front-left bin.", S(1, [14], 18),
  ans=O("The red one.", loc="Second from the right in the third row.", name="The red grip."),
  chk="s.R(2, s.g(row=3))")
E(2, B, "choice location:superlative location:row", "Put the silver valve from the front row into the bin at the front right.",
  S(1, [1], 19),
  ans=O("The leftmost one in the front row.", col="The silver one at the far left.",
        name="The leftmost valve.", size="The leftmost one."),
  chk="s.L(1, s.g(name='valve', color='silver'))")
E(2, B, "fragment:des location:row location:superlative", "Put the big black pedal, far left of the second row, into the blue bin.", S(1, [6], 20),
  ans=D("The grey one at the back.", name="The grey bin at the back."), chk="s.L(1, s.g(row=2))")
E(2, B, "question:count", "How many yellow grips are on the bench?", N(0))
E(2, B, "echo-replace question:where", "Where is the green bell?", W([9]),
  ans=O("No green one? The yellow bell, then."))
E(2, B, "echo-replace size", "Put the big sprocket into the bucket at the back.", S(1, [11], 20),
  ans=D("There's no bucket? Then the bin at the back."))
E(2, B, "quantity location:row", "Put the two red valves at the right end of the front row into the front-left bin.", S(1, [5], 18),
  ans=Q("One, then.") | O("Just the red one."))
E(2, B, "size correction", "Take the big silver pedal and put it into the rear bin.", S(1, [8], 20),
  ans=O("The small one, then, the silver pedal.", loc="The silver one in the second row.",
        col="The small silver one.", name="The silver pedal."))
# d3
E(3, B, "quantity inside", "Silver valves to the front-left bin.", S(3, [1, 3, 4], 18),
  ans=Q("All three on the bench."), chk="s.g(name='valve', color='silver')")
E(3, B, "plain location:ordinal location:row", "Take the yellow bell, second row, second from the right.", S(1, [9], 19),
  ans=D("The bin on the right.", loc="Front right."), chk="s.R(2, s.g(row=2))")
E(3, B, "fragment:des", "I need the chain moved.", S(1, [13], 20),
  ans=D("Rear bin.", loc="The one at the back."))
E(3, B, "quantity:all", "Pedals into the black box.", S(3, [6, 7, 8], 21), ans=Q("All three."))
E(3, B, "location:row fragment:des", "The red one at the right end of the front row.",
  S(1, [5], 19), ans=D("Front-right bin.", loc="Front right."), chk="s.R(1, s.g(row=1))")
E(3, B, "size location:row location:superlative", "Move the big sprocket at the left end of the third row out of the way.", S(1, [11], 20),
  ans=D("Into the bin at the back.", loc="The back one."), chk="s.L(1, s.g(row=3))")
E(3, B, "quantity:both inside location:row", "Grips from the right end of the third row into the bin at the front left.", S(2, [14, 15], 18),
  ans=Q("Both."), chk="s.g(name='grip')")
E(3, B, "polite", "The saddle, please.", S(1, [17], 18), ans=D("Front-left bin.", loc="Front left."))
E(3, B, "size location:row", "Small black pedal, second row.", S(1, [7], 21),
  ans=D("Box, back right.", name="The black box."))
E(3, B, "fragment:obj", "Into the rear bin.", S(1, [16], 20),
  ans=O("The pump.", loc="The pump in the back row.", col="The black pump.") | Q("One. The pump."))
E(3, B, "quantity:both fragment:des", "Bells.", S(2, [9, 10], 19),
  ans=Q("Both of them.") | D("Front-right bin.", loc="Front right."))
E(3, B, "location:ordinal location:row", "The pedal second from the left in the second row.",
  S(1, [7], 20), ans=D("The bin at the back.", loc="Back."), chk="s.L(2, s.g(name='pedal'))")
E(3, B, "correction size", "The big sprocket. No, the small one.", S(1, [12], 19),
  ans=D("Bin, front right.", loc="Front right."))
# d4
E(4, B, "echo-replace", "Blue valves.", S(1, [2], 20),
  ans=O("No blue ones? Then the black one.") | Q("Just one.") | D("Rear bin.", loc="The back one."))
E(4, B, "conjunction echo-replace", "The silver pedal and the blue bell.", S(2, [8, 9], 18),
  ans=O("No blue bell? The yellow one, then.") | D("Front-left bin.", loc="Front left."))
E(4, B, "choice location:row", "Put the pedal from the second row away.", S(1, [6], 21),
  ans=O("The big one.", loc="The one at the far left of the second row.", col="The big black one.",
        name="The big black pedal.") | D("The black box.", loc="Back right, the black box."),
  chk="s.L(1, s.g(row=2))")
E(4, B, "quantity inside", "Five grips.", S(2, [14, 15], 20),
  ans=Q("Both, then.") | D("Bin at the back.", loc="The back one."))
E(4, B, "correction location:ordinal location:row", "The green sprocket, third row, second from the left.", S(1, [12], 19),
  ans=O("Silver. The small one.", loc="Second from the left in the third row.",
        size="The small silver one.", name="The small sprocket.") | D("Front-right bin.", loc="Front right."),
  chk="s.L(2, s.g(row=3))")
E(4, B, "echo-replace fragment:obj", "Into the bucket.", S(1, [17], 21),
  ans=D("No bucket? The black box, then.", loc="The black box at the back right.") | O("The saddle.")
  | Q("One, the saddle."))
E(4, B, "quantity location:row fragment:des", "Three red ones from the front row.", S(1, [5], 19),
  ans=Q("Only one, then.") | O("The red valve.") | D("Right bin.", loc="On the right."))
E(4, B, "quantity inside", "Silver valves, four of them.", S(3, [1, 3, 4], 18),
  ans=Q("Three, then. The ones on the bench.") | D("Front-left bin.", loc="Front left."))
E(4, B, "fragment:des", "Bells into the green one.", S(2, [9, 10], 20),
  ans=Q("Both.") | D("No green one. The grey bin at the back.", loc="The grey bin at the back."))

# ---------------------------------------------------------------- aquarium_shelf
# d1
E(1, A, "size location:row",
  "Take the big black heater from the second row and put it into the blue bucket at the back.",
  S(1, [6], 18), tchk="s.B(1, s.cg('bucket'))")
E(1, A, "location:row location:ordinal",
  "Third row, third from the left: the pink coral. Put it on the white tray.",
  S(1, [12], 19), chk="s.L(3, s.g(row=3))")
E(1, A, "quantity:all location:row inside",
  "Put all the white pebbles from the front row into the green box.",
  S(3, [1, 3, 4], 20), chk="s.g(name='pebble', color='white', row=1)")
E(1, A, "location:middle inside",
  "The middle one of the three white pebbles on the shelf goes into the front bucket.",
  S(1, [3], 17), chk="s.M(s.g(name='pebble', color='white'))", tchk="s.F(1, s.cg('bucket'))")
E(1, A, "quantity:both polysemy:orange location:row", "Put both orange corals, the big one and the small one at the left of the third row, into the blue bucket at the back.",
  S(2, [10, 11], 18), chk="s.g(name='coral', color='orange')")
E(1, A, "conjunction",
  "Take the castle and the grey airstone and place them in the bucket at the front.",
  S(2, [9, 13], 17))
E(1, A, "question:count inside", "How many shells are on the tray?", N(1), chk="[21]")
E(1, A, "question:what inside", "What is on the white tray?", W([21, 22]), chk="s.ins(19)")
E(1, A, "question:where", "Where are the airstones?", W([9, 16]), chk="s.g(name='airstone')")
E(1, A, "polysemy:orange location:row", "The orange shell in the back row goes into the green box.",
  S(1, [15], 20), chk="s.g(name='shell', color='orange', rowb=1)")
E(1, A, "polite location:row", "The siphon from the second row into the front bucket, please.",
  S(1, [8], 17))
E(1, A, "size location:ordinal location:row", "Move the small black heater, second from the left in the second row, onto the white tray at the front left.", S(1, [7], 19), chk="s.L(2, s.g(row=2))")
E(1, A, "location:superlative", "The pebble closest to the robot goes into the back bucket.",
  S(1, [3], 18), chk="s.N(s.g(name='pebble'))")
E(1, A, "quantity polite", "One white pebble into the green box, please.", S(1, [1, 3, 4], 20),
  ans=O("Any of them."), chk="s.g(name='pebble', color='white')")
E(1, A, "exclusion inside", "Every shell on the shelf except the pink one goes into the front bucket.",
  S(2, [14, 15], 17), chk="[i for i in s.g(name='shell') if s.obj[i]['color'] != 'pink']")
E(1, A, "location:superlative location:row",
  "Take the rightmost item of the front row and put it into the back bucket.",
  S(1, [5], 18), chk="s.R(1, s.g(row=1))")
E(1, A, "location:row location:superlative size",
  "In the second row from the back, the leftmost piece, the big orange coral, goes into the green box.",
  S(1, [10], 20), chk="s.L(1, s.g(rowb=2))")
# d2
E(2, A, "echo-replace location:ordinal location:row", "Put the red coral, third from the left in the third row, into the green box.", S(1, [12], 20),
  ans=O("No red coral? The pink one, then."), chk="s.L(3, s.g(row=3))")
E(2, A, "choice location:comparative", "Put the heater into the bucket at the back.", S(1, [7], 18),
  ans=O("The smaller of the two.", loc="Second from the left in the second row.",
        col="The small black one.", name="The small heater."), chk="s.L(2, s.g(row=2))")
E(2, A, "choice inside", "Put the white pebbles into the blue bucket.", S(3, [1, 3, 4], 17),
  ans=D("The one at the front.", name="The blue bucket at the front.") | Q("All three."))
E(2, A, "quantity polysemy:orange", "Move four orange corals onto the tray.", S(2, [10, 11], 19),
  ans=Q("Two, then. Both of them."))
E(2, A, "echo-replace inside location:row location:superlative", "Put the pink shell at the right end of the front row into the basket.", S(1, [5], 19),
  ans=D("No basket? The white tray, then."), chk="s.R(1, s.g(row=1))")
E(2, A, "correction location:row location:superlative", "Put the grey castle at the right end of the third row into the white box at the back left.", S(1, [13], 20),
  ans=D("Green, sorry. The green box."), chk="s.R(1, s.g(row=3))")
E(2, A, "echo-replace polysemy:orange", "Put the orange airstone into the back bucket.",
  S(1, [16], 18), ans=O("No orange one? The blue airstone, then."))
E(2, A, "choice location:superlative", "Put the coral into the front bucket.", S(1, [12], 17),
  ans=O("The pink one.", loc="The rightmost coral.", size="The small pink one.", name="The pink coral."),
  chk="s.R(1, s.g(name='coral'))")
E(2, A, "question:count inside", "How many castles are in the green box?", N(0), chk="s.ins(20)")
E(2, A, "quantity location:row", "Put the three heaters from the second row into the back bucket.", S(2, [6, 7], 18),
  ans=Q("Both, then."))
E(2, A, "correction", "Move the white airstone onto the tray.", S(1, [9], 19),
  ans=O("Grey.", loc="The grey one in the second row.", name="The grey airstone.",
        size="The grey airstone."))
E(2, A, "fragment:des choice location:ordinal location:row", "Put the green siphon, second row, third from the left, into the red bucket.", S(1, [8], 18),
  ans=D("The blue one at the back.", name="The blue bucket at the back."), chk="s.L(3, s.g(row=2))")
E(2, A, "correction question:where", "Where is the purple coral?", W([12]),
  ans=O("The pink one, I mean."))
E(2, A, "choice location:row", "Take the shell at the back and put it into the front bucket.",
  S(1, [14], 17),
  ans=O("The white one.", loc="The left one of the two.", name="The white shell.", size="The white shell."),
  chk="s.L(1, s.g(name='shell', rowb=1))")
E(2, A, "size", "Put the big pink coral onto the tray.", S(1, [12], 19),
  ans=O("The small one, then. The pink coral.", size="The small pink one."))
E(2, A, "echo-replace polysemy:orange", "Put the orange one at the back into the basket.",
  S(1, [15], 20), ans=D("No basket here? Then the green box.") | O("The orange shell."),
  chk="s.B(1, s.g(color='orange'))")
# d3
E(3, A, "quantity inside", "Pebbles into the green box.", S(4, [1, 2, 3, 4], 20),
  ans=Q("All four on the shelf."), chk="s.g(name='pebble')")
E(3, A, "fragment:des", "The castle.", S(1, [13], 18), ans=D("Back bucket.", loc="The one at the back."))
E(3, A, "quantity:all", "Corals to the front bucket.", S(3, [10, 11, 12], 17), ans=Q("All three."))
E(3, A, "size", "Big heater out of the way.", S(1, [6], 20),
  ans=D("Green box.", loc="Back left, the green box."))
E(3, A, "quantity inside", "Shells onto the tray.", S(3, [5, 14, 15], 19),
  ans=Q("All three on the shelf."), chk="s.g(name='shell')")
E(3, A, "fragment:des", "The siphon.", S(1, [8], 17), ans=D("Bucket, front.", loc="Front."))
E(3, A, "location:superlative location:row", "The thing on the far right of the second row.",
  S(1, [9], 18), ans=D("The blue bucket at the back.", loc="Back."), chk="s.R(1, s.g(row=2))")
E(3, A, "size polysemy:orange", "Put the small orange coral away.", S(1, [11], 19),
  ans=D("White tray.", loc="Front left."))
E(3, A, "fragment:obj polysemy:orange", "Into the green box.", S(1, [15], 20),
  ans=O("The orange shell.", loc="The orange shell in the back row.") | Q("One. The orange shell."))
E(3, A, "location:ordinal location:row", "White pebbles, front row, the two on the right.",
  S(2, [3, 4], 17), ans=D("Front bucket.", loc="Front."),
  chk="s.Rs(2, s.g(name='pebble', color='white', row=1))")
E(3, A, "quantity:all", "Move the airstones.", S(2, [9, 16], 19),
  ans=D("Tray.", loc="Front left.") | Q("Both."))
E(3, A, "correction", "The pink coral. No, the pink shell in the front row.", S(1, [5], 20),
  ans=D("Green box.", loc="Back left."), chk="s.g(name='shell', color='pink', row=1)")
# d4
E(4, A, "echo-replace", "Red pebbles.", S(1, [2], 18),
  ans=O("No red ones? The grey one, then.", loc="The grey pebble, second from the left in the front row.",
        name="The grey pebble.") | Q("One.") | D("Back bucket.", loc="Back."),
  chk="s.L(2, s.g(row=1))")
E(4, A, "choice fragment:obj", "The heater.", S(1, [6], 20),
  ans=O("Big one.", loc="Far left of the second row.", col="The big black one.", name="The big heater.")
  | D("Green box.", loc="Back left."), chk="s.L(1, s.g(row=2))")
E(4, A, "quantity inside", "Six shells.", S(3, [5, 14, 15], 19),
  ans=Q("Three, then. All on the shelf.") | D("Tray.", loc="Front left."))
E(4, A, "choice fragment:obj", "Drop it in the bucket.", S(1, [13], 17),
  ans=O("The grey castle.") | Q("One, the castle.") | D("The front one.", name="The blue bucket at the front."))
E(4, A, "correction", "The yellow siphon.", S(1, [8], 18),
  ans=O("Green. It's green.", name="The green siphon.") | D("Back bucket.", loc="Back."))
E(4, A, "quantity", "Pink corals, three of them.", S(1, [12], 19),
  ans=Q("Just the one.") | D("White tray.", loc="Front left."))
E(4, A, "echo-replace fragment:obj", "Put it in the basket.", S(1, [14], 20),
  ans=O("The white shell at the back.") | Q("One.")
  | D("No basket? Then the green box.", loc="The green box, back left."))
E(4, A, "quantity", "Airstones, three.", S(2, [9, 16], 17),
  ans=Q("Both.") | D("Front bucket.", loc="Front."))
E(4, A, "correction", "The purple castle.", S(1, [13], 20),
  ans=O("Grey.", name="The grey castle.") | D("Green box.", loc="Back left."))
E(4, A, "echo-replace inside", "Black pebbles.", S(3, [1, 3, 4], 18),
  ans=O("No black ones? The white ones, then.") | Q("All the white ones on the shelf.")
  | D("Back bucket.", loc="Back."))
E(4, A, "correction size", "Small blue heater.", S(1, [7], 19),
  ans=O("Black. The small black one.") | D("Tray.", loc="Front left."))

# ---------------------------------------------------------------- game_table
# d1
E(1, G, "location:ordinal location:row",
  "Take the white pawn third from the left in the front row and put it into the brown box on the right.",
  S(1, [3], 20), chk="s.L(3, s.g(row=1))", tchk="s.R(1, s.cg('box'))")
E(1, G, "quantity:both", "Put both black pawns into the black tray at the back.", S(2, [2, 5], 22),
  chk="s.g(name='pawn', color='black')")
E(1, G, "location:middle", "Move the middle one of the three red meeples into the white bowl.",
  S(1, [9], 21), chk="s.M(s.g(name='meeple', color='red'))")
E(1, G, "polysemy:orange location:row location:superlative", "Put the orange at the right end of the third row into the white bowl at the back left.", S(1, [15], 21), chk="s.R(1, s.g(row=3))")
E(1, G, "polysemy:orange inside", "Put the orange tokens into the tray.", S(2, [16, 17], 22),
  ans=Q("Both of them."), chk="s.g(name='token', color='orange')")
E(1, G, "size", "The big black rook goes into the brown box on the left.", S(1, [12], 19),
  tchk="s.L(1, s.cg('box'))")
E(1, G, "question:count inside", "How many pawns are standing on the table?", N(6),
  chk="s.g(name='pawn')")
E(1, G, "question:what inside", "What is in the brown box on the left?", W([23, 24]), chk="s.ins(19)")
E(1, G, "question:where", "Where is the yellow meeple?", W([10]))
E(1, G, "conjunction", "Put the blue meeple and the green token into the right-hand brown box.",
  S(2, [8, 18], 20))
E(1, G, "location:superlative location:row",
  "Pick up the pawn at the far right end of the front row and drop it onto the tray.",
  S(1, [6], 22), chk="s.R(1, s.g(row=1))")
E(1, G, "exclusion", "Every meeple except the red ones goes into the bowl.", S(2, [8, 10], 21),
  chk="[i for i in s.g(name='meeple') if s.obj[i]['color'] != 'red']")
E(1, G, "quantity inside", "Take one white pawn and put it onto the tray.", S(1, [1, 3, 4, 6], 22),
  ans=O("Any of them."), chk="s.g(name='pawn', color='white')")
E(1, G, "size location:ordinal location:row", "The small white rook, third row, third from the left, into the brown box on the right.", S(1, [14], 20), chk="s.L(3, s.g(row=3))")
E(1, G, "location:superlative", "Move the meeple nearest to the robot onto the black tray.",
  S(1, [9], 22), chk="s.N(s.g(name='meeple'))")
E(1, G, "location:ordinal location:row",
  "Second row, second from the right: that yellow meeple goes into the left brown box.",
  S(1, [10], 19), chk="s.R(2, s.g(row=2))")
E(1, G, "location:compound", "The front-left pawn goes into the white bowl.", S(1, [1], 21),
  chk="s.L(1, s.g(name='pawn', row=1))")
# d2
E(2, G, "echo-replace polysemy:orange", "Put the orange rook into the bowl.", S(1, [14], 21),
  ans=O("No orange rook? The white one, then."))
E(2, G, "choice location:superlative", "Put the pawn onto the tray.", S(1, [1], 22),
  ans=O("The leftmost one in the front row.", col="The white one on the far left.",
        name="The leftmost pawn.", size="The leftmost pawn."), chk="s.L(1, s.g(name='pawn'))")
E(2, G, "choice inside", "Put the tokens into the brown box.", S(3, [16, 17, 18], 20),
  ans=D("The right one.", name="The brown box on the right.") | Q("All three on the table."),
  chk="s.g(name='token')")
E(2, G, "quantity location:row", "Put three black rooks from the left side of the third row onto the black tray.", S(2, [12, 13], 22), ans=Q("Both, then."))
E(2, G, "echo-replace location:row", "Put the green meeple from the second row into the white bowl at the back left.", S(1, [8], 21),
  ans=O("No green meeple? The blue one."))
E(2, G, "echo-replace polysemy:orange", "Put the orange into the basket.", S(1, [15], 21),
  ans=D("No basket? Then the white bowl."))
E(2, G, "choice location:middle", "Put the red meeple onto the tray.", S(1, [9], 22),
  ans=O("The middle one.", col="The red one in the middle.", name="The middle red meeple.",
        size="The middle red one."), chk="s.M(s.g(name='meeple', color='red'))")
E(2, G, "size location:row", "Put the big white rook from the third row into the bowl at the back.", S(1, [14], 21),
  ans=O("The small one, then. The white rook.", size="The small white one."))
E(2, G, "correction", "Put the black pawns onto the white tray.", S(2, [2, 5], 22),
  ans=D("It's black. The black tray.") | Q("Both."))
E(2, G, "question:count", "How many yellow tokens are on the table?", N(0))
E(2, G, "correction question:where", "Where is the purple token?", W([18]),
  ans=O("The green one, I mean."))
E(2, G, "quantity", "Put five black pawns into the right brown box.", S(2, [2, 5], 20),
  ans=Q("Both, then."))
E(2, G, "choice polysemy:orange inside", "Put the orange token into the brown box on the right.",
  S(1, [16], 20),
  ans=O("The left one of the two.", col="The orange one on the left.", name="The left orange token.",
        size="The left one."), chk="s.L(1, s.g(name='token', color='orange'))")
E(2, G, "choice size", "Put the rook into the brown box on the left.", S(1, [12], 19),
  ans=O("The big one.", loc="The leftmost rook.", col="The big black one.", name="The big rook."),
  chk="s.L(1, s.g(name='rook'))")
E(2, G, "echo-replace size location:ordinal location:row", "Put the small black rook, second from the left in the third row, into the bucket.", S(1, [13], 21),
  ans=D("No bucket? The bowl at the back, then."), chk="s.L(2, s.g(row=3))")
# d3
E(3, G, "quantity inside", "White pawns onto the tray.", S(4, [1, 3, 4, 6], 22),
  ans=Q("All four on the table."), chk="s.g(name='pawn', color='white')")
E(3, G, "polysemy:orange fragment:des", "The orange.", S(1, [15], 21),
  ans=D("White bowl.", loc="Back left.") | Q("One."))
E(3, G, "quantity:all", "Meeples into the right brown box.", S(5, [7, 8, 9, 10, 11], 20),
  ans=Q("All five."))
E(3, G, "plain", "Pick up the yellow meeple.", S(1, [10], 22), ans=D("Tray.", loc="Back right."))
E(3, G, "location:row", "The two rooks on the left side of the third row.", S(2, [12, 13], 19),
  ans=D("Left brown box.", loc="Front left."), chk="s.Ls(2, s.g(name='rook', row=3))")
E(3, G, "fragment:obj", "Into the bowl.", S(1, [18], 21),
  ans=O("The green token.") | Q("One, the green token."))
E(3, G, "polysemy:orange quantity inside", "Orange tokens.", S(2, [16, 17], 22),
  ans=Q("Both.") | D("Black tray.", loc="Back right."))
E(3, G, "quantity:both", "Black pawns, both of them.", S(2, [2, 5], 19),
  ans=D("Brown box, left.", loc="Front left."))
E(3, G, "plain", "The white rook.", S(1, [14], 20),
  ans=D("The brown box on the right.", loc="Right."))
E(3, G, "exclusion polysemy:orange inside", "Tokens, but not the green one.", S(2, [16, 17], 21),
  ans=D("Bowl.", loc="Back left.") | Q("Both orange ones on the table."))
E(3, G, "correction size", "The big rook. Sorry, the small black one.", S(1, [13], 21),
  ans=D("Bowl.", loc="Back left."))
E(3, G, "location:ordinal location:row", "The pawn second from the right in the front row.",
  S(1, [5], 22), ans=D("The tray at the back right.", loc="Back right."),
  chk="s.R(2, s.g(name='pawn', row=1))")
E(3, G, "location:middle location:row", "The token in the middle of the back row.", S(1, [17], 19),
  ans=D("Left brown box.", loc="Front left."), chk="s.M(s.g(rowb=1))")
# d4
E(4, G, "echo-replace", "Purple pawns.", S(2, [2, 5], 21),
  ans=O("No purple? Black, then.") | Q("Both black ones.") | D("Bowl.", loc="Back left."))
E(4, G, "choice location:superlative", "The meeple.", S(1, [11], 19),
  ans=O("The one on the far right of the second row.", col="The red one at the far right.",
        name="The rightmost meeple.", size="The rightmost one.") | D("Left brown box.", loc="Front left."),
  chk="s.R(1, s.g(name='meeple'))")
E(4, G, "choice polysemy:orange fragment:obj", "Into the brown box.", S(1, [15], 19),
  ans=O("The orange.", col="The orange. The fruit.") | Q("One, the orange.")
  | D("The one on the left.", name="The brown box on the left."))
E(4, G, "quantity", "Seven meeples.", S(5, [7, 8, 9, 10, 11], 22),
  ans=Q("All five, then.") | D("The black tray.", loc="Back right."))
E(4, G, "correction", "The blue rook.", S(1, [14], 20),
  ans=O("No, the white one.", name="The white rook.") | D("Right brown box.", loc="Front right."))
E(4, G, "echo-replace quantity inside", "Tokens into the bucket.", S(3, [16, 17, 18], 22),
  ans=Q("All three on the table.") | D("No bucket? The tray, then.", loc="The black tray at the back right."))
E(4, G, "quantity", "Two green tokens.", S(1, [18], 21),
  ans=Q("Just the one.") | D("Bowl.", loc="Back left."))
E(4, G, "correction polysemy:orange", "The orange pawn.", S(1, [1], 22),
  ans=O("White. The one at the far left of the front row.", loc="The far-left pawn in the front row.",
        name="The leftmost pawn.") | D("Tray.", loc="Back right."),
  chk="s.L(1, s.g(name='pawn'))")
E(4, G, "echo-replace", "Yellow rooks.", S(2, [12, 13], 19),
  ans=O("No yellow ones? The black ones, then.") | Q("Both black ones.") | D("Left brown box.", loc="Front left."))
