from common import *
O, B, M, W = "orchard", "breakfast", "market_cn", "workshop"
BOWL, BUCKET, TRAY = 8, 9, 10
LBOX, RBOX, BASKET = 10, 11, 12
MBOWL, MBASKET, MBOX = 9, 10, 11
LBIN, MBIN, RBIN = 10, 11, 12

# ---------------- dataset 1: complete and matching ----------------
E(1, O, "Could you put the big peach into the bowl, please?",
  SA("the big peach", "just the one", "into the bowl", "the bowl on the left", "the big one on the left"),
  sort(1, s(O, name="peach", size="big"), BOWL))
E(1, O, "Chuck both purple plums in the bucket.",
  SA("the purple plums", "both of them", "in the bucket", "the bucket on the right", "both of them"),
  sort(2, s(O, name="plum", color="purple"), BUCKET))
E(1, O, "Into the bucket with the kiwi, please.",
  SA("the kiwi", "just the one", "the bucket", "the bucket on the right", "the kiwi at the back"),
  sort(1, s(O, name="kiwi"), BUCKET))
E(1, O, "What's in the bowl?", QA(loc="in the bowl", interr="what is in it"), objs(s(O, place=BOWL)))
E(1, O, "How many peaches are there on the table?", QA(loc="on the table", obj="peaches", interr="how many"),
  cnt(len(s(O, name="peach"))))
E(1, O, "Um, where is the red plum?", QA(obj="the red plum", interr="where it is"), objs(s(O, name="plum", color="red")))
E(1, O, "Pop the leftmost peach onto the tray.",
  SA("the big peach", "one", "onto the tray", "the tray at the back", "the one on the left"),
  sort(1, s(O, name="peach", pick="left"), TRAY))
E(1, O, "Move a small peach to the bucket, would you?",
  SA("a small peach", "one", "to the bucket", "the bucket on the right", "any of them",
     Obj_color="either of the small ones"),
  sort(1, s(O, name="peach", size="small"), BUCKET))
E(1, O, "Transfer 2 purple plums onto the tray.",
  SA("the purple plums", "2", "onto the tray", "the tray at the back", "both purple ones"),
  sort(2, s(O, name="plum", color="purple"), TRAY))
E(1, B, "Stick the two big eggs in the left box.",
  SA("the big eggs", "two", "in the box", "the left one", "both big ones"),
  sort(2, s(B, name="egg", size="big"), LBOX))
E(1, B, "Please drop the blue cup into the basket.",
  SA("the blue cup", "just the one", "into the basket", "the basket at the back", "the blue cup on the left"),
  sort(1, s(B, name="cup", color="blue"), BASKET))
E(1, B, "What is on the table right now?", QA(loc="on the table", interr="what is there"), objs(s(B)))
E(1, B, "How many brown eggs are there?", QA(loc="on the table", obj="brown eggs", interr="how many"),
  cnt(len(s(B, name="egg", color="brown"))))
E(1, B, "Load every small tomato into the basket, thanks.",
  SA("the small tomatoes", "all of them", "into the basket", "the basket at the back", "all of them"),
  sort(2, s(B, name="tomato", size="small"), BASKET))
E(1, B, "I'd like the red can moved to the right box.",
  SA("the red can", "one", "the box", "the box on the right", "the can"),
  sort(1, s(B, name="can", color="red"), RBOX))
E(1, B, "Where's the lemon?", QA(obj="the lemon", interr="where"), objs(s(B, name="lemon", place=None)))
E(1, B, "Transfer the nearest egg to the left box.",
  SA("the egg nearest to you", "one", "to the box on the left", "the left one", "the nearest one"),
  sort(1, s(B, name="egg", pick="nearest"), LBOX))
E(1, W, "Shift the big red cup into the middle bin.",
  SA("the big red cup", "just that one", "into the bin", "the middle one", "the red one"),
  sort(1, s(W, name="cup", color="red", size="big"), MBIN))
E(1, W, "Put all the white cups into the bin on the right.",
  SA("the white cups", "all of them", "the bin on the right", "the right one", "all of them"),
  sort(2, s(W, name="cup", color="white"), RBIN))
E(1, W, "How many cans can you see?", QA(loc="on the table", obj="cans", interr="how many"), cnt(len(s(W, name="can"))))
E(1, W, "What's in the middle bin?", QA(loc="in the middle bin", interr="what is in it"), objs(s(W, place=MBIN)))
E(1, W, "Grab the small apple and drop it in the left bin.",
  SA("the small apple", "one", "in the bin on the left", "the left one", "the small one"),
  sort(1, s(W, name="apple", size="small"), LBIN))
E(1, W, "Take one ball and put it in the right bin.",
  SA("a ball", "one", "in the bin on the right", "the right one", "any of them",
     Obj_color="either one is fine", Obj_size="either one is fine"),
  sort(1, s(W, name="ball"), RBIN))
E(1, W, "Put the orange ball in the bin at the back.",
  SA("the orange ball", "one", "in the bin at the back", "the one at the back", "the orange one"),
  sort(1, s(W, name="ball", color="orange"), MBIN))
E(1, W, "Hmm, what is in the right bin?", QA(loc="in the right bin", interr="what is in it"), objs(s(W, place=RBIN)))
E(1, M, "Put the big peach in the box, please.",
  SA("the big peach", "one", "in the box", "the box at the back", "the big one"),
  sort(1, s(M, name="peach", size="big"), MBOX))
E(1, M, "How many strawberries are on the table?", QA(loc="on the table", obj="strawberries", interr="how many"),
  cnt(len(s(M, name="strawberry"))))
E(1, M, "Where is the kiwi?", QA(obj="the kiwi", interr="where"), objs(s(M, name="kiwi", place=None)))
E(1, M, "Put the farthest strawberry into the basket.",
  SA("the farthest strawberry", "one", "into the basket", "the basket on the right", "the one farthest away"),
  sort(1, s(M, name="strawberry", pick="farthest"), MBASKET))
E(1, M, "Could you move a couple of strawberries to the bowl?",
  SA("strawberries", "two", "to the bowl", "the bowl on the left", "any of them",
     Obj_color="any of them", Obj_size="any of them"),
  sort(2, s(M, name="strawberry"), MBOWL))
E(1, M, "The green mango goes in the basket.",
  SA("the green mango", "one", "in the basket", "the basket on the right", "the green one"),
  sort(1, s(M, name="mango", color="green"), MBASKET))

# ---------------- dataset 2: complete but mismatching ----------------
E(2, O, "Put three small peaches in the bucket.",
  SA("both small peaches", "oh, only two? then both of them", "in the bucket", "the bucket on the right", "both of them"),
  sort(2, s(O, name="peach", size="small"), BUCKET))
E(2, O, "Chuck the green plum into the bowl.",
  SA("sorry, I meant the red plum", "just one", "into the bowl", "the bowl on the left", "the red plum at the front"),
  sort(1, s(O, name="plum", color="red"), BOWL))
E(2, O, "Drop the purple plum on the tray.",
  SA("the purple plum on the left", "one", "on the tray", "the tray at the back", "the one on the left"),
  sort(1, s(O, name="plum", color="purple", pick="left"), TRAY))
E(2, O, "Put the big peach into the basket.",
  SA("the big peach", "one", "the bowl then", "the bowl on the left", "the big one"),
  sort(1, s(O, name="peach", size="big"), BOWL))
E(2, O, "Move the kiwi to the box, please.",
  SA("the kiwi", "one", "oh, the tray", "the tray at the back", "the kiwi"),
  sort(1, s(O, name="kiwi"), TRAY))
E(2, O, "Where's the yellow peach?",
  QA(obj="I meant the big pink one", interr="where", location="on the table"), objs(s(O, name="peach", size="big")))
E(2, O, "How many lemons are on the table?", QA(loc="on the table", obj="lemons", interr="how many"), cnt(0))
E(2, B, "Put five eggs in the basket.",
  SA("all the eggs", "all four then", "in the basket", "the basket at the back", "all of them"),
  sort(4, s(B, name="egg"), BASKET))
E(2, B, "Stick the small brown egg into the bowl.",
  SA("the small brown egg", "one", "the box on the left", "the left one", "the small brown one"),
  sort(1, s(B, name="egg", color="brown", size="small"), LBOX))
E(2, B, "Please put the big green tomato in the right box.",
  SA("sorry, the small green one", "one", "in the right box", "the right one", "the green one"),
  sort(1, s(B, name="tomato", color="green"), RBOX))
E(2, B, "Drop the yellow cup in the basket.",
  SA("the blue one, sorry", "one", "in the basket", "the basket at the back", "the blue cup"),
  sort(1, s(B, name="cup", color="blue"), BASKET))
E(2, B, "Move the white egg into the middle box.",
  SA("the small white egg", "one", "the box on the left", "the left one", "the one at the front"),
  sort(1, s(B, name="egg", color="white", pick="front"), LBOX))
E(2, B, "What's in the middle box?",
  QA(loc="in the box on the right", interr="what is in it", Des_location="the one on the right"), objs(s(B, place=RBOX)))
E(2, B, "Where is the green can?", QA(obj="the red can, sorry", interr="where"), objs(s(B, name="can")))
E(2, W, "Put the small red cup in the left bin.",
  SA("the big red one", "one", "in the left bin", "the left one", "the red cup"),
  sort(1, s(W, name="cup", color="red"), LBIN))
E(2, W, "Put three white cups in the middle bin.",
  SA("the two white cups", "just the two", "in the middle bin", "the middle one", "both of them"),
  sort(2, s(W, name="cup", color="white"), MBIN))
E(2, W, "Pop the orange ball into the front bin.",
  SA("the orange ball", "one", "the bin on the right", "the right one", "the orange one"),
  sort(1, s(W, name="ball", color="orange"), RBIN))
E(2, W, "Move the green apple into the right bin.",
  SA("sorry, the big red apple", "one", "into the right bin", "the right one", "the big red one"),
  sort(1, s(W, name="apple", size="big"), RBIN))
E(2, W, "Put the cup into the bucket.",
  SA("the white cup nearest to you", "one", "the bin on the left", "the left one", "the one nearest to you"),
  sort(1, s(W, name="cup", pick="nearest"), LBIN))
E(2, W, "Where is the blue ball?", QA(obj="I mean the yellow one", interr="where"), objs(s(W, name="ball", color="yellow")))
E(2, W, "How many blue cans are there?", QA(loc="on the table", obj="blue cans", interr="how many"), cnt(0))
E(2, M, "Put the red mango in the bowl.",
  SA("the yellow mango", "one", "in the bowl", "the bowl on the left", "the yellow one"),
  sort(1, s(M, name="mango", color="yellow"), MBOWL))
E(2, M, "Put four strawberries in the basket.",
  SA("the strawberries", "then all three", "in the basket", "the basket on the right", "all of them"),
  sort(3, s(M, name="strawberry"), MBASKET))
E(2, M, "Put the strawberry into the box.",
  SA("the strawberry on the left", "one", "into the box", "the box at the back", "the one on the left"),
  sort(1, s(M, name="strawberry", pick="left"), MBOX))
E(2, M, "Could you move the big peach into the bin?",
  SA("the big peach", "one", "the basket, sorry", "the basket on the right", "the big one"),
  sort(1, s(M, name="peach", size="big"), MBASKET))
E(2, M, "What's in the bucket?",
  QA(loc="I meant the basket", interr="what is in it", Des_name="I meant the basket"), objs(s(M, place=MBASKET)))

# ---------------- dataset 3: incomplete but matching ----------------
E(3, O, "I want the plums.",
  SA("all three plums", "all three", "into the bucket", "the bucket on the right", "all of them"),
  sort(3, s(O, name="plum"), BUCKET))
E(3, O, "I want small peaches.",
  SA("the small peaches", "two of them", "into the bowl", "the bowl on the left", "both of them"),
  sort(2, s(O, name="peach", size="small"), BOWL))
E(3, O, "Er, put the kiwi away.",
  SA("the kiwi", "one", "on the tray", "the tray at the back", "the kiwi"),
  sort(1, s(O, name="kiwi"), TRAY))
E(3, O, "Grab the big peach.",
  SA("the big peach", "one", "the bucket", "the bucket on the right", "the big one"),
  sort(1, s(O, name="peach", size="big"), BUCKET))
E(3, O, "What's in there?", QA(loc="in the bowl", interr="what", Des_name="the bowl"), objs(s(O, place=BOWL)))
E(3, O, "Uh, how many purple ones are there?", QA(loc="on the table", obj="the purple plums", interr="how many"),
  cnt(len(s(O, name="plum", color="purple"))))
E(3, O, "Move one to the bucket.",
  SA("a purple plum", "just one", "to the bucket", "the bucket on the right", "either one",
     Obj_size="either purple one"),
  sort(1, s(O, name="plum", color="purple"), BUCKET))
E(3, O, "The peaches, please.",
  SA("all three peaches", "all three", "onto the tray", "the tray at the back", "all of them"),
  sort(3, s(O, name="peach"), TRAY))
E(3, B, "Put the brown eggs away, please.",
  SA("the brown eggs", "both", "in the left box", "the left one", "both of them", Obj_size="both brown ones"),
  sort(2, s(B, name="egg", color="brown"), LBOX))
E(3, B, "I want tomatoes in the basket.",
  SA("all three tomatoes", "all three", "in the basket", "the basket at the back", "all of them"),
  sort(3, s(B, name="tomato"), BASKET))
E(3, B, "Load the cup.",
  SA("the blue cup", "one", "into the basket", "the basket at the back", "the cup"),
  sort(1, s(B, name="cup"), BASKET))
E(3, B, "How many eggs?", QA(loc="on the table", obj="eggs", interr="how many"), cnt(len(s(B, name="egg"))))
E(3, B, "What's in the box?",
  QA(loc="in the box on the right", interr="what", Des_location="the one on the right"), objs(s(B, place=RBOX)))
E(3, B, "Put two in the right box.",
  SA("the white eggs", "two", "in the right box", "the right one", "both white ones"),
  sort(2, s(B, name="egg", color="white"), RBOX))
E(3, B, "Um, move the can.",
  SA("the red can", "one", "into the box on the right", "the right one", "the can"),
  sort(1, s(B, name="can"), RBOX))
E(3, W, "I want the white cups.",
  SA("the white cups", "both", "the middle bin", "the one in the middle", "both of them"),
  sort(2, s(W, name="cup", color="white"), MBIN))
E(3, W, "Grab two cans, um...",
  SA("the cans", "two", "the right bin", "the one on the right", "both of them"),
  sort(2, s(W, name="can"), RBIN))
E(3, W, "Drop the yellow ball.",
  SA("the yellow ball", "one", "in the left bin", "the left one", "the yellow one"),
  sort(1, s(W, name="ball", color="yellow"), LBIN))
E(3, W, "Could you put it in the middle bin?",
  SA("the small apple", "just one", "the middle bin", "the middle one", "the small red apple"),
  sort(1, s(W, name="apple", size="small"), MBIN))
E(3, W, "What's in the bin?", QA(loc="in the middle bin", interr="what", Des_location="the middle one"),
  objs(s(W, place=MBIN)))
E(3, W, "How many apples?", QA(loc="on the table", obj="apples", interr="how many"), cnt(len(s(W, name="apple"))))
E(3, M, "I'd like the strawberries.",
  SA("the strawberries", "all three", "the bowl", "the bowl on the left", "all of them"),
  sort(3, s(M, name="strawberry"), MBOWL))
E(3, M, "Take the green mango, please.",
  SA("the green mango", "one", "into the box", "the box at the back", "the green one"),
  sort(1, s(M, name="mango", color="green"), MBOX))
E(3, M, "Put the small peach in the, uh...",
  SA("the small peach", "one", "the basket", "the basket on the right", "the small one"),
  sort(1, s(M, name="peach", size="small"), MBASKET))
E(3, M, "What's in it?", QA(loc="in the basket", interr="what", Des_name="the basket"), objs(s(M, place=MBASKET)))
E(3, M, "Move a couple to the bowl.",
  SA("strawberries", "two", "to the bowl", "the bowl on the left", "any of them",
     Obj_color="any of them", Obj_size="any of them"),
  sort(2, s(M, name="strawberry"), MBOWL))

# ---------------- dataset 4: incomplete and mismatching ----------------
E(4, O, "I want three purple plums.",
  SA("the purple plums", "oh, then both purple ones", "in the bowl", "the bowl on the left", "both of them"),
  sort(2, s(O, name="plum", color="purple"), BOWL))
E(4, O, "Grab the green kiwi.",
  SA("sorry, the brown kiwi", "one", "the bucket", "the bucket on the right", "the kiwi"),
  sort(1, s(O, name="kiwi"), BUCKET))
E(4, O, "Where is the green one?", QA(obj="I meant the kiwi", interr="where", Obj_color="sorry, I meant the brown kiwi"), objs(s(O, name="kiwi")))
E(4, O, "Put the peach away.",
  SA("the small peach at the back", "one", "in the bucket", "the bucket on the right", "the one at the back"),
  sort(1, s(O, name="peach", pick="back"), BUCKET))
E(4, O, "Move four peaches.",
  SA("all the peaches", "all three then", "the tray", "the tray at the back", "all of them"),
  sort(3, s(O, name="peach"), TRAY))
E(4, O, "Into the box with it.",
  SA("the red plum", "one", "the bowl, sorry", "the bowl on the left", "the red plum at the front"),
  sort(1, s(O, name="plum", color="red"), BOWL))
E(4, O, "I want two kiwis.",
  SA("the kiwi", "oh, just the one then", "the tray", "the tray at the back", "the kiwi"),
  sort(1, s(O, name="kiwi"), TRAY))
E(4, B, "I want five tomatoes.",
  SA("all the tomatoes", "all three then", "the left box", "the left one", "all of them"),
  sort(3, s(B, name="tomato"), LBOX))
E(4, B, "Put the yellow egg away.",
  SA("the small brown egg, sorry", "one", "in the basket", "the basket at the back", "the small brown one"),
  sort(1, s(B, name="egg", color="brown", size="small"), BASKET))
E(4, B, "Grab the bottle.",
  SA("I mean the red can", "one", "the right box", "the right one", "the can"),
  sort(1, s(B, name="can"), RBOX))
E(4, B, "Move both to the middle box.",
  SA("the small tomatoes", "both", "the left box", "the left one", "both small ones"),
  sort(2, s(B, name="tomato", size="small"), LBOX))
E(4, B, "The big tomato, two of them.",
  SA("the big tomato", "oh, just the one", "the basket", "the basket at the back", "the big one"),
  sort(1, s(B, name="tomato", size="big"), BASKET))
E(4, B, "Both white ones into the bucket.",
  SA("the white eggs", "both", "the right box", "the right one", "both of them"),
  sort(2, s(B, name="egg", color="white"), RBOX))
E(4, B, "Move the green egg.",
  SA("the big brown egg", "one", "the left box", "the left one", "the big brown one"),
  sort(1, s(B, name="egg", color="brown", size="big"), LBOX))
E(4, W, "Put three cans in.",
  SA("the cans", "both then", "the left bin", "the left one", "both of them"),
  sort(2, s(W, name="can"), LBIN))
E(4, W, "Grab the blue cup.",
  SA("the red one", "one", "the right bin", "the right one", "the red cup"),
  sort(1, s(W, name="cup", color="red"), RBIN))
E(4, W, "Put the ball away.",
  SA("the yellow ball", "one", "the middle bin", "the middle one", "the one nearest to you"),
  sort(1, s(W, name="ball", pick="nearest"), MBIN))
E(4, W, "Where is the purple one?", QA(obj="I mean the silver can", interr="where"), objs(s(W, name="can", color="silver")))
E(4, W, "I want six apples.",
  SA("the apples", "both then", "the left bin", "the left one", "both of them", Obj_size="both of them"),
  sort(2, s(W, name="apple"), LBIN))
E(4, W, "Put the small red cup away.",
  SA("the big red one, sorry", "one", "the middle bin", "the middle one", "the red cup"),
  sort(1, s(W, name="cup", color="red"), MBIN))
E(4, M, "I want four peaches.",
  SA("the peaches", "both then", "the bowl", "the bowl on the left", "both of them", Obj_size="both of them"),
  sort(2, s(M, name="peach"), MBOWL))
E(4, M, "Take the blue mango.",
  SA("the green one", "one", "the box", "the box at the back", "the green mango"),
  sort(1, s(M, name="mango", color="green"), MBOX))
E(4, M, "Put a watermelon in.",
  SA("I meant a strawberry", "one", "the basket", "the basket on the right", "any of them",
     Obj_color="a strawberry, any of them", Obj_size="a strawberry, any of them"),
  sort(1, s(M, name="strawberry"), MBASKET))
E(4, M, "Move the strawberry, please.",
  SA("the strawberry at the front", "one", "into the bowl", "the bowl on the left", "the one at the front"),
  sort(1, s(M, name="strawberry", pick="front"), MBOWL))
E(4, M, "Where's the orange one?", QA(obj="I meant the yellow mango", interr="where"), objs(s(M, name="mango", color="yellow")))
E(4, M, "I want three big peaches.",
  SA("the big peach", "just the big one then", "the basket on the right", "the right one", "the big one"),
  sort(1, s(M, name="peach", size="big"), MBASKET))

if __name__ == "__main__":
    if "show" in sys.argv: show()
    else: write("en", f"{ROOT}/en.jsonl")
