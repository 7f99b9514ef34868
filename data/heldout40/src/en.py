# English episodes of blind set 40, typed by hand.  Users: bar staff, post-office clerks,
# bike mechanics and board-game players whose English is a second language (missing articles,
# wrong prepositions, odd word order, present tense, "how many there is").
# E(dataset, scene, say, answers, expect, kind, chk)
from common import E, A, sort, cnt, objs, rank, middle

B, P, K = 'bar_counter', 'parcel_counter', 'bike_stand'

# ---------------------------------------------------------------- bar_counter, dataset 1
E(1, B, "Please you take the big jigger and put it in bucket of the left side.",
  A(o="the big jigger, the silver one", d="the bucket on left side", q="only one"),
  sort(1, [6], 18), "plain size learner:prep")
E(1, B, "How many olive there is on the counter?",
  A(loc="on the counter, not in tray", o="the olives, all colour"),
  cnt(5), "question:count inside learner:number")
E(1, B, "What there is inside the black tray?",
  A(loc="the black tray, at back on the left", d="the black tray"),
  objs([22, 23]), "question:what inside learner:order")
E(1, B, "I want three green olive go in the bucket which is empty.",
  A(o="the green olives on the counter", d="the empty bucket, on right", q="three"),
  sort(3, [1, 3, 4], 19), "quantity inside container:state learner:plural")
E(1, B, "Take the olive in the middle of front row and put it to the black tray.",
  A(o="the green olive in the middle", d="the black tray", q="one"),
  sort(1, [3], 20), "location:middle location:row learner:prep",
  chk=lambda s: middle(s.loose(row=0.285)))
E(1, B, "The corkscrew, you put into the bucket on right.",
  A(o="the corkscrew", d="the bucket on right side", q="one"),
  sort(1, [13], 19), "plain learner:order",
  chk=lambda s: {'to': rank(s.conts('bucket'), 'right')})
E(1, B, "Take one cherry and put in white bowl.",
  A(o="any cherry, is not important", d="the white bowl", q="one"),
  sort(1, [10, 11], 21), "quantity inside learner:article")
E(1, B, "Give the black jigger into the right bucket.",
  A(o="the small black jigger", d="the bucket on the right", q="one"),
  sort(1, [8], 19), "plain learner:verb")
E(1, B, "Where is the strainer?",
  A(o="the strainer", loc="on the counter"),
  objs([14]), "question:where")
E(1, B, "All coaster put to the black tray, please.",
  A(o="both coasters, white and black", d="the black tray", q="all, two"),
  sort(2, [15, 16], 20), "quantity:all polite learner:number learner:order")
E(1, B, "Take second olive from the right and put in the left bucket.",
  A(o="the green one, second from right", d="the bucket on left, with the bottle", q="one"),
  sort(1, [4], 18), "location:ordinal learner:article",
  chk=lambda s: rank(s.loose('olive'), 'right', 2))
E(1, B, "How many thing there is in the bucket on left side?",
  A(loc="the bucket on left side", d="the left bucket"),
  cnt(1), "question:count inside learner:number")
E(1, B, "Put the orange to the white bowl.",
  A(o="the orange, the fruit", d="the white bowl", q="one"),
  sort(1, [17], 21), "polysemy:orange learner:prep")
E(1, B, "Both black olive, put them in the tray.",
  A(o="the two black olives", d="the black tray", q="both, two"),
  sort(2, [2, 5], 20), "quantity:both learner:plural")
E(1, B, "The olive most close to you, put it into white bowl.",
  A(o="the olive most near to you, in middle of front", d="white bowl", q="one"),
  sort(1, [3], 21), "location:superlative learner:comparative",
  chk=lambda s: rank(s.loose('olive'), 'near'))
E(1, B, "All the olive except the black, put in left bucket.",
  A(o="the green olives on the counter", d="the left bucket", q="all the green, three"),
  sort(3, [1, 3, 4], 18), "exclusion quantity:all inside learner:article")
E(1, B, "Put mint and orange in the white bowl, both.",
  A(o="the mint and the orange", d="the white bowl", q="two, one mint one orange"),
  sort(2, [12, 17], 21), "conjunction polysemy:orange learner:article")
E(1, B, "Please move the silver thing what is most right in third row into left bucket.",
  A(o="the strainer, most right in third row", d="left bucket", q="one"),
  sort(1, [14], 18), "location:row location:superlative learner:relative",
  chk=lambda s: rank(s.loose(color='silver', row=0.590), 'right'))
E(1, B, "Cherry on the right, put it in bucket where is the bottle.",
  A(o="the right cherry", d="the bucket with the bottle, on left", q="one"),
  sort(1, [11], 18), "location:superlative inside container:state learner:article",
  chk=lambda s: rank(s.loose('cherry'), 'right'))

# ---------------------------------------------------------------- bar_counter, dataset 2
E(2, B, "Take four green olive and put in the right bucket.",
  A(q="only three there is? ok, then three", o="the green olives on counter", d="right bucket"),
  sort(3, [1, 3, 4], 19), "quantity inside learner:plural")
E(2, B, "Put the small jigger in the white bowl.",
  A(o="the silver one, on the left of black one", Obj_color="the silver one",
    d="the white bowl", q="one, the silver one, on the left of black one"),
  sort(1, [7], 21), "choice size")
E(2, B, "Put the lemon in the black tray.",
  A(o="no lemon? ok, then the orange", d="the black tray", q="one"),
  sort(1, [17], 20), "echo-replace polysemy:orange")
E(2, B, "Take the red olive into left bucket.",
  A(o="sorry, not red, I mean black one on the right side", d="left bucket", q="one"),
  sort(1, [5], 18), "correction location:superlative learner:prep",
  chk=lambda s: rank(s.loose('olive', 'black'), 'right'))
E(2, B, "Put the mint in the green bucket.",
  A(o="the mint", d="no, is silver... the silver one on right", q="one"),
  sort(1, [12], 19), "correction fragment:des")
E(2, B, "Put the cherry into the basket.",
  A(o="the cherry on left", d="no basket? then the white bowl", q="one, the cherry on left"),
  sort(1, [10], 21), "choice echo-replace",
  chk=lambda s: rank(s.loose('cherry'), 'left'))
E(2, B, "Put the green olive in the bucket which is empty.",
  A(o="the one most left", d="the empty one, on right", q="one, the one most left"),
  sort(1, [1], 19), "choice location:superlative container:state",
  chk=lambda s: rank(s.loose('olive', 'green'), 'left'))
E(2, B, "Put the coaster in the black tray.",
  A(o="the white one", Obj_location="the white one, more left", d="the black tray", q="one, the white one"),
  sort(1, [15], 20), "choice fragment:obj")
E(2, B, "Put the big jigger in the bucket.",
  A(o="the big silver jigger", d="the left one", q="one"),
  sort(1, [6], 18), "choice:des fragment:des",
  chk=lambda s: {'to': rank(s.conts('bucket'), 'left')})
E(2, B, "Put the black olive in the middle to the white bowl.",
  A(o="there is two? the one on right side", d="white bowl", q="one, the one on right side"),
  sort(1, [5], 21), "location:middle choice",
  chk=lambda s: rank(s.loose('olive', 'black'), 'right'))
E(2, B, "Take three silver jigger and put in right bucket.",
  A(q="only two? ok, two", o="the silver jiggers, big and small", d="right bucket"),
  sort(2, [6, 7], 19), "quantity learner:plural")
E(2, B, "Where is the blue coaster?",
  A(o="sorry, black one", loc="on the counter"),
  objs([16]), "question:where correction")
E(2, B, "How many red cherry there is in the white bowl?",
  A(loc="the white bowl", d="the white bowl"),
  cnt(0), "question:count learner:number")
E(2, B, "Put the black jigger in the tray of white.",
  A(o="the black jigger", d="ah sorry, white bowl I mean", q="one"),
  sort(1, [8], 21), "correction look-alike learner:prep")
E(2, B, "Put the second cherry from left in the silver bowl.",
  A(o="second cherry from left", d="not silver, the white bowl", q="one"),
  sort(1, [11], 21), "location:ordinal correction",
  chk=lambda s: rank(s.loose('cherry'), 'left', 2))
E(2, B, "Put the black muddler in left bucket.",
  A(o="is brown? ok, that muddler", d="left bucket", q="one"),
  sort(1, [9], 18), "echo-replace")
E(2, B, "Put the unripe olive in the black tray.",
  A(o="the green one most close to you", d="black tray", q="one, the green one most close to you"),
  sort(1, [3], 20), "choice polysemy:unripe location:superlative",
  chk=lambda s: rank(s.loose('olive', 'green'), 'near'))
E(2, B, "The coaster what is in the front row, put in the black tray.",
  A(o="no, sorry, back row; the white coaster", d="the black tray", q="one"),
  sort(1, [15], 20), "location:row correction learner:relative")

# ---------------------------------------------------------------- bar_counter, dataset 3
E(3, B, "I want the green olives.",
  A(q="all three", d="into bucket of right side", o="the green olives on counter"),
  sort(3, [1, 3, 4], 19), "quantity inside learner:prep")
E(3, B, "Put cherries in the tray.",
  A(q="two, both of them", o="the cherries on counter", d="the black tray"),
  sort(2, [10, 11], 20), "quantity inside learner:article")
E(3, B, "Take the big jigger.",
  A(d="to the white bowl", o="the big jigger", q="one"),
  sort(1, [6], 21), "size")
E(3, B, "Put in the bucket on left.",
  A(o="the strainer", q="one, the strainer", d="the left bucket"),
  sort(1, [14], 18), "fragment:obj")
E(3, B, "How many black olive?",
  A(loc="on the counter", o="the black olives"),
  cnt(2), "question:count learner:number")
E(3, B, "Put the mint.",
  A(d="in the white bowl", o="the mint", q="one"),
  sort(1, [12], 21), "plain learner:verb")
E(3, B, "Coasters into the bowl.",
  A(q="all of them", o="the coasters, white and black", d="the white bowl"),
  sort(2, [15, 16], 21), "quantity")
E(3, B, "What there is inside?",
  A(loc="in the black tray", d="the black tray"),
  objs([22, 23]), "question:what inside learner:order")
E(3, B, "Take the corkscrew, please.",
  A(d="the bucket without bottle", o="the corkscrew", q="one"),
  sort(1, [13], 19), "fragment:des container:state polite")
E(3, B, "I want olives in the left bucket.",
  A(q="two, any two", o="any olives, colour is not important", d="left bucket"),
  sort(2, [1, 2, 3, 4, 5], 18), "quantity")
E(3, B, "Put the orange one.",
  A(d="to the tray", o="the orange, the fruit at the back", q="one"),
  sort(1, [17], 20), "polysemy:orange learner:verb")
E(3, B, "Take the olive on the right.",
  A(d="into the bucket on the right too", o="the olive most right", q="one"),
  sort(1, [5], 19), "location:superlative",
  chk=lambda s: rank(s.loose('olive'), 'right'))
E(3, B, "Jigger small black.",
  A(d="white bowl please", q="one", o="the small black jigger"),
  sort(1, [8], 21), "size fragment:obj learner:order")

# ---------------------------------------------------------------- bar_counter, dataset 4
E(4, B, "I want five green olive.",
  A(q="three is there? then three", d="put in left bucket", o="the green olives on counter"),
  sort(3, [1, 3, 4], 18), "quantity inside learner:plural")
E(4, B, "Take the small jigger.",
  A(o="the black one", d="to the white bowl", q="one, the black one"),
  sort(1, [8], 21), "choice size")
E(4, B, "Put the lime in bucket.",
  A(o="no lime? then the mint, is also green", d="bucket on the right", q="one"),
  sort(1, [12], 19), "echo-replace choice:des learner:article")
E(4, B, "Cherries to the basket.",
  A(q="both", d="no basket? ok, to the black tray", o="the two cherries on counter"),
  sort(2, [10, 11], 20), "quantity echo-replace inside")
E(4, B, "Take the coaster.",
  A(o="the black one", d="to the bowl", q="one, the black one"),
  sort(1, [16], 21), "choice")
E(4, B, "Put the purple olive.",
  A(o="not purple, black; the one more left", d="the tray", q="one"),
  sort(1, [2], 20), "correction location:comparative",
  chk=lambda s: rank(s.loose('olive', 'black'), 'left'))
E(4, B, "Where is the yellow one?",
  A(o="sorry, I mean the black jigger", Obj_color="not yellow, black; the black jigger", loc="on the counter"),
  objs([8]), "question:where correction")
E(4, B, "Two orange.",
  A(q="only one? ok one", d="put in the white bowl", o="the orange"),
  sort(1, [17], 21), "quantity polysemy:orange learner:plural")
E(4, B, "Strainer to the box.",
  A(d="no box? then the bucket, the empty one", o="the strainer", q="one"),
  sort(1, [14], 19), "echo-replace container:state learner:article")
E(4, B, "The big black jigger, put it.",
  A(o="ah no, the small black one", d="to the right bucket", q="one"),
  sort(1, [8], 19), "correction size")
E(4, B, "Olive in middle, the black.",
  A(o="hmm, two only; then the one on left side", d="black tray", q="one, the one on left side"),
  sort(1, [2], 20), "location:middle choice learner:order",
  chk=lambda s: rank(s.loose('olive', 'black'), 'left'))

# ---------------------------------------------------------------- parcel_counter, dataset 1
E(1, P, "Put the big parcel in the brown box.",
  A(o="the big brown parcel", d="the brown box", q="one"),
  sort(1, [5], 14), "plain size")
E(1, P, "How many postcard there is on the counter?",
  A(loc="on the counter, not in basket", o="postcards"),
  cnt(4), "question:count inside learner:number")
E(1, P, "What is inside of the yellow basket?",
  A(loc="the yellow basket", d="the yellow basket"),
  objs([17, 18]), "question:what inside learner:prep")
E(1, P, "Take the mailer and put him in the tray in front.",
  A(o="the yellow mailer", d="the tray in front, near to you", q="one"),
  sort(1, [8], 12), "plain learner:pronoun",
  chk=lambda s: {'to': rank(s.conts('tray'), 'front')})
E(1, P, "Both letter, put in the basket please.",
  A(q="both, two", o="the two letters on the counter", d="the yellow basket"),
  sort(2, [9, 10], 15), "quantity:both inside polite learner:plural")
E(1, P, "Parcel in the middle, put to the back tray.",
  A(o="the parcel in the middle, small brown", d="the tray at the back", q="one"),
  sort(1, [6], 13), "location:middle learner:article",
  chk=lambda s: middle(s.loose('parcel')))
E(1, P, "Take the postcard most close to you and put it to the box.",
  A(o="the blue postcard most near", d="the brown box", q="one"),
  sort(1, [3], 14), "location:superlative learner:comparative",
  chk=lambda s: rank(s.loose('postcard'), 'near'))
E(1, P, "Put the clipboard into tray which is more far.",
  A(o="the clipboard", d="the tray more far, at the back", q="one"),
  sort(1, [11], 13), "location:comparative learner:comparative",
  chk=lambda s: {'to': rank(s.conts('tray'), 'far')})
E(1, P, "Put all blue postcard in the front tray.",
  A(q="all, two", o="the blue postcards", d="the front tray"),
  sort(2, [1, 3], 12), "quantity:all learner:plural")
E(1, P, "The second postcard from left, put it to the basket.",
  A(o="the white postcard, second from left", d="the yellow basket", q="one"),
  sort(1, [2], 15), "location:ordinal learner:prep",
  chk=lambda s: rank(s.loose('postcard'), 'left', 2))
E(1, P, "I want one letter in the brown box.",
  A(o="any letter, no matter", d="the brown box", q="one"),
  sort(1, [9, 10], 14), "quantity")
E(1, P, "Everything in second row except the parcels, put in back tray.",
  A(o="the yellow mailer", d="the back tray", q="one"),
  sort(1, [8], 13), "exclusion location:row learner:article")
E(1, P, "Put the small white parcel and the clipboard in the front tray.",
  A(o="the small white parcel and the clipboard", d="the front tray", q="two"),
  sort(2, [7, 11], 12), "conjunction size inside")
E(1, P, "How many thing is in the brown box?",
  A(loc="the brown box", d="the brown box"),
  cnt(1), "question:count inside learner:number")
E(1, P, "Letter on right side, put to the basket of yellow.",
  A(o="the letter on the right", d="the yellow basket", q="one"),
  sort(1, [10], 15), "location:superlative learner:prep",
  chk=lambda s: rank(s.loose('letter'), 'right'))
E(1, P, "The yellow thing in the front row put in the box.",
  A(o="the yellow postcard", d="brown box", q="one"),
  sort(1, [4], 14), "location:row inside learner:order")

# ---------------------------------------------------------------- parcel_counter, dataset 2
E(2, P, "Put the small parcel in the brown box.",
  A(o="the white one", Obj_location="the right one, white", d="the brown box", q="one, the white one"),
  sort(1, [7], 14), "choice size inside")
E(2, P, "Put the parcel in the grey tray.",
  A(o="the big one", d="the one at the back", q="one, the big one"),
  sort(1, [5], 13), "choice choice:des size")
E(2, P, "Put three letter in the basket.",
  A(q="only two on counter? ok, two", o="the letters on the counter", d="the yellow basket"),
  sort(2, [9, 10], 15), "quantity inside learner:plural")
E(2, P, "Put the red postcard to the box.",
  A(o="sorry, no red; the yellow postcard", d="the brown box", q="one"),
  sort(1, [4], 14), "correction")
E(2, P, "Put the clipboard in the bin.",
  A(o="the clipboard", d="no bin? ok, the tray in front", q="one"),
  sort(1, [11], 12), "echo-replace")
E(2, P, "Put the middle postcard in the back tray.",
  A(o="there is four; the white one", d="back tray", q="one, the white one"),
  sort(1, [2], 13), "location:middle choice")
E(2, P, "Put the envelope in the basket.",
  A(o="no envelope? then the yellow mailer", d="the basket", q="one"),
  sort(1, [8], 15), "echo-replace")
E(2, P, "Put the blue postcard in the brown box.",
  A(o="the one most left", d="the brown box", q="one, the one most left"),
  sort(1, [1], 14), "choice location:superlative",
  chk=lambda s: rank(s.loose('postcard', 'blue'), 'left'))
E(2, P, "Put the letter in the right tray.",
  A(o="the letter on left", d="the front one, near you", q="one, the letter on left"),
  sort(1, [9], 12), "choice choice:des",
  chk=lambda s: rank(s.loose('letter'), 'left'))
E(2, P, "Where is the green clipboard?",
  A(o="is brown, sorry; the clipboard", loc="on the counter"),
  objs([11]), "question:where correction")
E(2, P, "How many parcel there is in the yellow basket?",
  A(loc="the yellow basket", d="the yellow basket"),
  cnt(0), "question:count inside learner:number")
E(2, P, "Put the big white parcel to the front tray.",
  A(o="no, not big, the small white one", d="front tray", q="one"),
  sort(1, [7], 12), "correction size inside")
E(2, P, "Put the brown thing to the basket.",
  A(o="the clipboard", q="one, the clipboard", d="yellow basket"),
  sort(1, [11], 15), "choice fragment:obj")
E(2, P, "Put the postcard of the yellow in the yellow box.",
  A(o="the yellow postcard", d="sorry, yellow basket, not box", q="one"),
  sort(1, [4], 15), "correction look-alike inside learner:prep")
E(2, P, "Take two big parcel to back tray.",
  A(q="only one big? ok one", o="the big parcel", d="back tray"),
  sort(1, [5], 13), "quantity size learner:plural")
E(2, P, "What there is in the tray?",
  A(loc="the front one", d="the tray in front"),
  objs([]), "question:what choice:des")

# ---------------------------------------------------------------- parcel_counter, dataset 3
E(3, P, "Postcards in the brown box.",
  A(q="all of them", o="the postcards on the counter", d="the brown box"),
  sort(4, [1, 2, 3, 4], 14), "quantity quantity:all inside")
E(3, P, "Take the mailer.",
  A(d="the tray in front", o="the mailer", q="one"),
  sort(1, [8], 12), "plain")
E(3, P, "Put to the back tray.",
  A(o="the clipboard", q="one, the clipboard", d="back tray"),
  sort(1, [11], 13), "fragment:obj")
E(3, P, "What is in?",
  A(loc="the brown box", d="the brown box"),
  objs([16]), "question:what inside")
E(3, P, "I want the white letters.",
  A(q="both", d="in the tray at back", o="the white letters on counter"),
  sort(2, [9, 10], 13), "quantity inside")
E(3, P, "Parcels, small.",
  A(q="the two", d="front tray", o="the small parcels on the counter"),
  sort(2, [6, 7], 12), "quantity size inside learner:order")
E(3, P, "How many there is of the blue?",
  A(o="blue postcards", loc="on the counter"),
  cnt(2), "question:count learner:number")
E(3, P, "Put the big parcel.",
  A(d="in the brown box", o="the big parcel", q="one"),
  sort(1, [5], 14), "size learner:verb")
E(3, P, "The letter on left side.",
  A(d="to the yellow basket", o="the letter on left", q="one"),
  sort(1, [9], 15), "location:superlative fragment:obj",
  chk=lambda s: rank(s.loose('letter'), 'left'))
E(3, P, "Put yellow postcard.",
  A(d="the tray at the back", o="the yellow postcard on counter", q="one"),
  sort(1, [4], 13), "inside learner:article")
E(3, P, "Take one postcard.",
  A(d="to the basket", o="any postcard", q="one"),
  sort(1, [1, 2, 3, 4], 15), "quantity")
E(3, P, "Clipboard and mailer.",
  A(d="both in the front tray", q="two, one each", o="the clipboard and the mailer"),
  sort(2, [8, 11], 12), "conjunction fragment:obj")

# ---------------------------------------------------------------- parcel_counter, dataset 4
E(4, P, "I want five postcard.",
  A(q="four? ok, four", d="the brown box", o="the postcards on counter"),
  sort(4, [1, 2, 3, 4], 14), "quantity inside learner:plural")
E(4, P, "Take the small parcel.",
  A(o="the brown one", d="the back tray", q="one, the brown one"),
  sort(1, [6], 13), "choice size")
E(4, P, "Take the stamps.",
  A(o="no stamp? then the yellow postcard", q="one", d="the front tray"),
  sort(1, [4], 12), "echo-replace")
E(4, P, "Letters to the bucket.",
  A(q="both", d="no bucket? ok, the yellow basket", o="the letters on counter"),
  sort(2, [9, 10], 15), "quantity echo-replace inside")
E(4, P, "The green parcel.",
  A(o="no green... the small brown one", d="the brown box", q="one"),
  sort(1, [6], 14), "correction size")
E(4, P, "Put in the grey tray.",
  A(o="the clipboard", d="the one at the back", q="one, the clipboard"),
  sort(1, [11], 13), "fragment:obj choice:des fragment:des")
E(4, P, "Where is the black one?",
  A(o="sorry, I mean the yellow mailer", loc="on the counter"),
  objs([8]), "question:where correction")
E(4, P, "The blue postcard in middle.",
  A(o="only two? the one on right", d="front tray", q="one, the one on right"),
  sort(1, [3], 12), "location:middle choice",
  chk=lambda s: rank(s.loose('postcard', 'blue'), 'right'))
E(4, P, "Two mailer.",
  A(q="only one? ok one", d="in the basket", o="the mailer"),
  sort(1, [8], 15), "quantity learner:plural")
E(4, P, "How many in the blue box?",
  A(loc="sorry, the brown box", d="the brown box", o="things, any things"),
  cnt(1), "question:count inside correction")

# ---------------------------------------------------------------- bike_stand, dataset 1
E(1, K, "Put the big cog in the box on the left.",
  A(o="the big black cog", d="the left box", q="one"),
  sort(1, [6], 15), "plain size",
  chk=lambda s: {'to': rank(s.conts('box'), 'left')})
E(1, K, "How many lever is on the stand?",
  A(loc="on the stand, not in tray", o="levers"),
  cnt(5), "question:count inside learner:number")
E(1, K, "What is in the blue tray?",
  A(loc="the blue tray", d="the blue tray"),
  objs([18, 19]), "question:what inside")
E(1, K, "Put the blue lever in middle to the right box.",
  A(o="the middle one of the blue levers", d="the right box", q="one"),
  sort(1, [2], 16), "location:middle learner:article",
  chk=lambda s: middle(s.loose('lever', 'blue')))
E(1, K, "The lever in the middle, put him in the tray.",
  A(o="the yellow lever in the middle", d="the blue tray", q="one"),
  sort(1, [3], 14), "location:middle learner:pronoun",
  chk=lambda s: middle(s.loose('lever')))
E(1, K, "Both spoke into the box of the right.",
  A(q="both", o="the two spokes", d="the box on right side"),
  sort(2, [10, 11], 16), "quantity:both learner:prep learner:plural")
E(1, K, "Put the oil and the taillight to the left box.",
  A(o="the oil and the taillight", d="left box", q="two"),
  sort(2, [12, 13], 15), "conjunction learner:prep")
E(1, K, "Take all yellow lever and put in the bucket.",
  A(q="all, the two on the stand", o="yellow levers on the stand", d="the bucket"),
  sort(2, [3, 5], 17), "quantity:all inside learner:plural")
E(1, K, "Second lever from right side, put it in the left box.",
  A(o="the blue one, second from right", d="left box", q="one"),
  sort(1, [4], 15), "location:ordinal learner:article",
  chk=lambda s: rank(s.loose('lever'), 'right', 2))
E(1, K, "Where is the crank?",
  A(o="the crank", loc="on the stand"),
  objs([9]), "question:where")
E(1, K, "The blue lever nearest to you go to the bucket.",
  A(o="the blue lever most near you", d="the grey bucket", q="one"),
  sort(1, [2], 17), "location:superlative learner:verb",
  chk=lambda s: rank(s.loose('lever', 'blue'), 'near'))
E(1, K, "Spoke on left, put into tray.",
  A(o="the spoke on the left", d="the blue tray", q="one"),
  sort(1, [10], 14), "location:superlative learner:article",
  chk=lambda s: rank(s.loose('spoke'), 'left'))
E(1, K, "Put one black cog into right box.",
  A(o="any black cog", d="the right box", q="one"),
  sort(1, [6, 7], 16), "quantity learner:article")
E(1, K, "Everything silver in second row, put in left box.",
  A(q="all, the two", o="the silver cog and the crank", d="left box"),
  sort(2, [8, 9], 15), "location:row quantity:all learner:article")
E(1, K, "All the lever except blue ones put in box on right.",
  A(q="two, the yellow", o="the yellow levers on stand", d="right box"),
  sort(2, [3, 5], 16), "exclusion inside learner:plural")
E(1, K, "Put the blue lever except the middle one into the bucket.",
  A(q="two, the blue on the sides", o="blue levers, not the middle", d="the grey bucket"),
  sort(2, [1, 4], 17), "exclusion location:middle learner:plural",
  chk=lambda s: {'from': sorted(o.id for o in s.loose('lever', 'blue') if o.id != middle(s.loose('lever', 'blue')))})

# ---------------------------------------------------------------- bike_stand, dataset 2
E(2, K, "Put the small cog in the bucket.",
  A(o="the black one", Obj_location="the left one of the small", d="grey bucket", q="one, the black one"),
  sort(1, [7], 17), "choice size inside")
E(2, K, "Put the oil in the black box.",
  A(o="the green oil", d="the one on right side", q="one"),
  sort(1, [12], 16), "choice:des fragment:des",
  chk=lambda s: {'to': rank(s.conts('box'), 'right')})
E(2, K, "Put six lever in the left box.",
  A(q="five only? ok, all five", o="the levers on the stand", d="left box"),
  sort(5, [1, 2, 3, 4, 5], 15), "quantity inside learner:plural")
E(2, K, "Put the red oil to the bucket.",
  A(o="is green? ok, that oil", d="the bucket", q="one"),
  sort(1, [12], 17), "echo-replace")
E(2, K, "Put the chain into the right box.",
  A(o="no chain? then the crank", d="right box", q="one"),
  sort(1, [9], 16), "echo-replace")
E(2, K, "Put the spoke in the tray.",
  A(o="the right one", d="blue tray", q="one, the right one"),
  sort(1, [11], 14), "choice fragment:obj",
  chk=lambda s: rank(s.loose('spoke'), 'right'))
E(2, K, "Put the yellow lever in the middle to the left box.",
  A(o="two only; the one most right", d="left box", q="one, the one most right"),
  sort(1, [5], 15), "location:middle choice inside",
  chk=lambda s: rank(s.loose('lever', 'yellow'), 'right'))
E(2, K, "Put the taillight in the red box.",
  A(o="the taillight", d="sorry, black box, on left", q="one"),
  sort(1, [13], 15), "correction choice:des")
E(2, K, "Where is the yellow oil?",
  A(o="sorry, the green, the oil", loc="on the stand"),
  objs([12]), "question:where correction")
E(2, K, "How many thing there is in the grey bucket?",
  A(loc="the grey bucket", d="the grey bucket"),
  cnt(0), "question:count learner:number")
E(2, K, "Put the big silver cog in the bucket.",
  A(o="ah, the silver is small; the small silver one", d="the grey bucket", q="one"),
  sort(1, [8], 17), "correction size inside")
E(2, K, "Put the black cog in the back box.",
  A(o="the small one", d="the one on left side", q="one, the small one"),
  sort(1, [7], 15), "choice choice:des size")
E(2, K, "Put the crank into the basket.",
  A(o="the crank", d="no basket? the bucket then", q="one"),
  sort(1, [9], 17), "echo-replace")
E(2, K, "Put the second lever from the left in the green box.",
  A(o="second from left, the blue", d="sorry, not green; black box on the right", q="one"),
  sort(1, [2], 16), "location:ordinal correction",
  chk=lambda s: rank(s.loose('lever'), 'left', 2))
E(2, K, "How many cog there is in the red tray?",
  A(loc="sorry, the blue tray", d="the blue tray"),
  cnt(1), "question:count correction inside")

# ---------------------------------------------------------------- bike_stand, dataset 3
E(3, K, "I want the spokes.",
  A(q="both", d="in the left box", o="the two spokes"),
  sort(2, [10, 11], 15), "quantity")
E(3, K, "Levers in the bucket.",
  A(q="two, any two", o="any levers from the stand", d="the grey bucket"),
  sort(2, [1, 2, 3, 4, 5], 17), "quantity inside")
E(3, K, "Put the taillight.",
  A(d="box on right", o="the taillight", q="one"),
  sort(1, [13], 16), "plain learner:verb")
E(3, K, "Into the tray.",
  A(o="the crank", q="one, the crank", d="the blue tray"),
  sort(1, [9], 14), "fragment:obj")
E(3, K, "And inside, what is?",
  A(loc="the blue tray", d="the blue tray"),
  objs([18, 19]), "question:what inside learner:order")
E(3, K, "How many spoke?",
  A(loc="on the stand", o="spokes"),
  cnt(2), "question:count learner:number")
E(3, K, "Take the big cog.",
  A(d="to the bucket", o="the big cog", q="one"),
  sort(1, [6], 17), "size")
E(3, K, "The yellow lever most right.",
  A(d="in the left box", o="the yellow lever most right", q="one"),
  sort(1, [5], 15), "location:superlative fragment:obj",
  chk=lambda s: rank(s.loose('lever', 'yellow'), 'right'))
E(3, K, "Oil.",
  A(d="in right box", q="one", o="the oil"),
  sort(1, [12], 16), "fragment:obj")
E(3, K, "Put black cogs.",
  A(q="all, both", d="left box", o="the black cogs"),
  sort(2, [6, 7], 15), "quantity learner:verb")
E(3, K, "Lever second from left.",
  A(d="right box", o="the lever second from left", q="one"),
  sort(1, [2], 16), "location:ordinal fragment:obj",
  chk=lambda s: rank(s.loose('lever'), 'left', 2))
E(3, K, "I want one spoke.",
  A(d="into the blue tray", o="any spoke", q="one"),
  sort(1, [10, 11], 14), "quantity")

# ---------------------------------------------------------------- bike_stand, dataset 4
E(4, K, "Put silver thing in the bucket.",
  A(o="the crank", q="one, the crank", d="the grey bucket"),
  sort(1, [9], 17), "choice fragment:obj learner:article")
E(4, K, "I want seven lever.",
  A(q="five on stand? ok five", d="the box on right", o="the levers on the stand"),
  sort(5, [1, 2, 3, 4, 5], 16), "quantity inside learner:plural")
E(4, K, "Take the pump.",
  A(o="no pump? then the oil", d="left box", q="one"),
  sort(1, [12], 15), "echo-replace")
E(4, K, "Put the cog.",
  A(o="the small silver one", d="the bucket", q="one, the small silver one"),
  sort(1, [8], 17), "choice size inside learner:verb")
E(4, K, "Spokes to the black box.",
  A(q="both", d="the right one", o="the spokes"),
  sort(2, [10, 11], 16), "quantity choice:des fragment:des")
E(4, K, "The purple lever.",
  A(o="no purple... blue, the one most right", d="the blue tray", q="one"),
  sort(1, [4], 14), "correction location:superlative",
  chk=lambda s: rank(s.loose('lever', 'blue'), 'right'))
E(4, K, "Where is the white one?",
  A(o="sorry, I mean the red taillight", loc="on the stand"),
  objs([13]), "question:where correction")
E(4, K, "Two taillight.",
  A(q="one only? ok", d="to the bucket", o="the taillight"),
  sort(1, [13], 17), "quantity learner:plural")
E(4, K, "Yellow lever in middle.",
  A(o="then the left one of the two", d="right box", q="one, the left one of the two"),
  sort(1, [3], 16), "location:middle choice",
  chk=lambda s: rank(s.loose('lever', 'yellow'), 'left'))
E(4, K, "Put in the box.",
  A(o="the taillight", d="the left box", q="one, the taillight"),
  sort(1, [13], 15), "fragment:obj choice:des")
