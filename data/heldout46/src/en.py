# Blind set 46, English, typed by hand. Persona: someone typing on a phone in a hurry.
# d S | say | expect | answers | kind | check
TABLE = r"""
# ---------------- photo_desk (P) ----------------
1 P | pls put the big black lens in the red basket | s 1 6 19 | | size abbrev
1 P | put both silver batteries in teh tray thx | s 2 1,3 18 | | quantity:both inside typo abbrev | from=s.sel('battery','silver')
1 P | red strap 2 the left grey box pls | s 1 9 16 | | location:side abbrev | to=s.left(s.sel('box',cont=True))
1 P | move all the black batteries into the basekt | s 3 2,4,5 19 | | quantity:all typo | from=s.sel('battery','black')
1 P | grab a blue card n put it in the right box | s 1 10,12 17 | | quantity inside abbrev | from=s.sel('card','blue') && to=s.right(s.sel('box',cont=True))
1 P | pls put the middle battery in the red basket | s 1 3 19 | | location:middle abbrev | from=s.mid(s.sel('battery'))
1 P | put the black battery closest to u in the tray | s 1 4 18 | | location:superlative abbrev | from=s.near(s.sel('battery','black'))
1 P | put the small white lens in the back right box | s 1 8 17 | | size location:side
1 P | second card from the left 2 the red basket pls | s 1 11 19 | | location:ordinal abbrev | from=s.nth_left(s.sel('card'),2)
1 P | put the silver filter in teh right grey box thx | s 1 13 17 | | typo abbrev
1 P | put both caps in the red basket pls | s 2 14,15 19 | | quantity:both abbrev | from=s.sel('cap')
1 P | move the rightmost battery to the left box | s 1 5 16 | | location:superlative | from=s.right(s.sel('battery'))
1 P | put the 2 blue cards on the table in the right box | s 2 10,12 17 | | quantity inside | from=s.sel('card','blue')
1 P | put the red card n the red strap in the basket pls | s 2 9,11 19 | | conjunction abbrev
1 P | put the black cap in the left box then im done thx | s 1 14 16 | | run-on abbrev
1 P | put the battery on the far left in the basket its flat | s 1 1 19 | | location:superlative run-on | from=s.left(s.sel('battery'))
1 P | how many batteries r on the table | c 5 | | question:count inside abbrev | count=len(s.sel('battery'))
1 P | whats in the tray | o 20,21 | | question:what inside | objs=s.inside(18)
1 P | where r the blue cards | o 10,12,21 | | question:where inside abbrev | objs=s.all('card','blue')
2 P | put the big white lens in the red basket | s 1 8 19 | O=the small one then | size
2 P | put the blue strap in the tray pls | s 1 9 18 | O=oh its red the red one | colour correction abbrev
2 P | put 4 silver batteries in the basket | s 2 1,3 19 | q=ok both then | quantity inside
2 P | put the black battery in the red basket | s 1 5 19 | O=the one on the far right | choice location:superlative
2 P | put the white cap in the grey box | s 1 15 16 | D=the left one | choice destination
2 P | put the red card in the bucket | s 1 11 19 | D=no bucket ok the red basket then | echo-replace destination
2 P | put the green cap in the right box | s 1 14 17 | O=sorry the black one | colour correction
2 P | put the silver lens in the tray | s 1 8 18 | O=the white one i mean | colour correction
2 P | put 3 caps in the box on the right | s 2 14,15 17 | q=both then | quantity
2 P | put the blue card in the red basket | s 1 10 19 | O=the one on the left | choice inside | from=s.left(s.sel('card','blue'))
2 P | put the big black lens in the white tray | s 1 6 18 | D=oh its black the black tray then | destination echo-replace
2 P | put the middle silver battery in the basket | s 1 3 19 | O=the right one of the 2 | location:middle choice | from=s.right(s.sel('battery','silver'))
2 P | put the caps in the bin pls | s 2 14,15 19 | D=no bin then the red basket; q=both | echo-replace destination abbrev
2 P | put the yellow card in the back left box | s 1 11 16 | O=my bad the red one | colour correction
2 P | put the blue card in the box | s 1 12 17 | O=the right one; D=the right one | choice destination | from=s.right(s.sel('card','blue'))
2 P | how many green lenses r there | c 0 | | question:count colour abbrev
2 P | where is the silver card | o 10,12,21 | O=the blue ones i mean | question:where colour correction inside
2 P | where is the white battery | o 1,3,20 | O=silver ones sorry | question:where colour correction inside
3 P | i want the white cap | s 1 15 19 | D=the red basket | plain
3 P | black batteries pls | s 3 2,4,5 16 | q=all 3; D=the left grey box | quantity abbrev
3 P | put the small white lens away | s 1 8 18 | D=in the tray | size
3 P | blue cards in the right box | s 2 10,12 17 | q=both | quantity inside
3 P | put the red one in the basket | s 1 9 19 | O=the strap | name-less choice
3 P | grab a lens | s 1 6,7,8 18 | D=tray | quantity
3 P | the silver filter | s 1 13 17 | D=right box | plain
3 P | move the caps pls | s 2 14,15 16 | q=both; D=the left box | quantity:both abbrev
3 P | how many blue ones r on the table | c 2 | O=cards | question:count name-less inside abbrev | count=len(s.sel(color='blue'))
3 P | the big lens | s 1 6 16 | D=left box | size
3 P | put the strap away pls | s 1 9 19 | D=in the red basket | plain abbrev
3 P | move the middle card | s 1 11 17 | D=right box | location:middle | from=s.mid(s.sel('card'))
3 P | wheres the red one | o 11 | O=the card | question:where name-less
4 P | the green strap pls | s 1 9 18 | O=red sorry; D=the tray | colour correction abbrev
4 P | batteries in the bowl | s 2 1,2,3,4,5 19 | q=2; D=no bowl ok the basket | quantity echo-replace destination
4 P | the black lens | s 1 6 16 | O=the big one; D=left box | choice size
4 P | put 3 blue cards away | s 2 10,12 19 | q=ok 2 then; D=the red basket | quantity inside
4 P | the grey cap | s 1 15 17 | O=white one; D=back right box | colour
4 P | the small lens pls | s 1 8 18 | O=the white one; D=the tray | choice size abbrev
4 P | the middle cap | s 1 14 17 | O=the black one; D=right box | location:middle choice
4 P | put the purple card away | s 1 10 19 | O=blue the one on the left; D=basket | colour correction | from=s.left(s.sel('card','blue'))
4 P | where r the green ones | o 10,12,21 | O=sorry blue the cards | question:where name-less colour correction inside | objs=s.all('card','blue')
# ---------------- darkroom_bench (D) ----------------
1 D | put the big brown bottle in the bin pls | s 1 5 16 | | size abbrev
1 D | put all the yellow films in the front tray | s 3 1,3,4 13 | | quantity:all inside | from=s.sel('film','yellow') && to=s.front(s.sel('tray',cont=True))
1 D | put teh black film in the box | s 1 2 15 | | typo
1 D | put the red timer in the back tray thx | s 1 8 14 | | location:side abbrev | to=s.back(s.sel('tray',cont=True))
1 D | move the middle yellow film to the bin | s 1 3 16 | | location:middle | from=s.mid(s.sel('film','yellow'))
1 D | pls put a red clip in the black box | s 1 9,10 15 | | quantity inside abbrev | from=s.sel('clip','red')
1 D | put the small white bottle in the left tray | s 1 7 13 | | size location:side | to=s.left(s.sel('tray',cont=True))
1 D | put the grey thermometer in teh bin | s 1 12 16 | | typo
1 D | put the yellow film closest to u in the right tray | s 1 3 14 | | location:superlative abbrev | from=s.near(s.sel('film','yellow')) && to=s.right(s.sel('tray',cont=True))
1 D | put the leftmost clip in the bin | s 1 9 16 | | location:superlative | from=s.left(s.sel('clip'))
1 D | put both red clips in the black box pls | s 2 9,10 15 | | quantity:both inside abbrev | from=s.sel('clip','red')
1 D | put the film on the far right in the front tray | s 1 4 13 | | location:superlative | from=s.right(s.sel('film'))
1 D | put the black clip n the timer in the bin | s 2 8,11 16 | | conjunction abbrev
1 D | put everything in the back row in the bin | s 4 9,10,11,12 16 | | location:row quantity:all | from=s.row(s.rows())
1 D | put the second film from the left in teh back tray | s 1 2 14 | | location:ordinal typo | from=s.nth_left(s.sel('film'),2)
1 D | put the small brown bottle in the right tray its empty anyway | s 1 6 14 | | size run-on
1 D | how many films r on the table | c 4 | | question:count inside abbrev | count=len(s.sel('film'))
1 D | whats in the black box | o 17,18 | | question:what inside | objs=s.inside(15)
1 D | where r the red clips | o 9,10,18 | | question:where inside abbrev | objs=s.all('clip','red')
2 D | put the big white bottle in the bin | s 1 7 16 | O=the small one then | size
2 D | put the black film in the white tray | s 1 2 13 | D=the front one | choice destination
2 D | put 5 yellow films in the bin | s 3 1,3,4 16 | q=all 3 then | quantity inside
2 D | put the red clip in the box | s 1 9 15 | O=the one on the left | choice | from=s.left(s.sel('clip','red'))
2 D | put the green bottle in the bin | s 1 6 16 | O=brown the small one | colour correction
2 D | put the middle film in the back tray | s 1 2 14 | O=the black one | location:middle choice
2 D | put the timer in the bucket | s 1 8 16 | D=no bucket then the blue bin | echo-replace destination
2 D | put the black thermometer in the left tray | s 1 12 13 | O=grey sorry | colour correction
2 D | put 3 red clips in the box | s 2 9,10 15 | q=2 then | quantity inside
2 D | put the small brown bottle in the red box | s 1 6 15 | D=the black one i mean | destination correction
2 D | put the yellow film in the bin | s 1 1,3,4 16 | O=any of them | choice
2 D | put the white bottle in the tray | s 1 7 14 | D=back one | choice destination
2 D | how many blue clips r there | c 0 | | question:count colour abbrev
2 D | where is the white film | o 1,3,4,17 | O=the yellow ones | question:where colour correction inside
2 D | put the grey timer in the back tray | s 1 8 14 | O=oh red | colour correction
3 D | yellow films pls | s 2 1,3,4 13 | q=2; D=the front tray | quantity abbrev
3 D | put the timer away | s 1 8 16 | D=in the bin | plain
3 D | the black clip | s 1 11 15 | D=black box | plain
3 D | put the small white bottle somewhere | s 1 7 14 | D=the back tray | size
3 D | red clips in the bin | s 2 9,10 16 | q=both | quantity inside
3 D | the grey one | s 1 12 13 | O=the thermometer; D=the front tray | name-less
3 D | move the big bottle | s 1 5 15 | D=the black box | size
3 D | how many brown ones r on the table | c 2 | O=bottles | question:count name-less abbrev | count=len(s.sel(color='brown'))
3 D | put the film on the far left away | s 1 1 16 | D=the bin | location:superlative | from=s.left(s.sel('film'))
3 D | the bottles | s 3 5,6,7 14 | q=all of them; D=back tray | quantity:all
3 D | i want the thermometer moved | s 1 12 16 | D=bin | plain
3 D | where r the yellow ones | o 1,3,4,17 | O=films | question:where name-less inside abbrev | objs=s.all(color='yellow')
4 D | the white film | s 1 1 16 | O=yellow the one on the left; D=bin | colour correction | from=s.left(s.sel('film','yellow'))
4 D | clips in the bowl | s 2 9,10,11 15 | q=2; D=no bowl the box then | quantity echo-replace destination
4 D | the red clip | s 1 10 13 | O=the right one; D=front tray | choice | from=s.right(s.sel('clip','red'))
4 D | the big white bottle | s 1 7 16 | O=small one; D=bin | size
4 D | 4 red clips | s 2 9,10 15 | q=ok 2; D=black box | quantity inside
4 D | the middle film | s 1 2 14 | O=the black one; D=back tray | location:middle choice
4 D | the blue timer pls | s 1 8 13 | O=red; D=front tray | colour correction abbrev
4 D | put the yellow film away | s 1 3 16 | O=the one in the middle; D=the bin | choice location:middle | from=s.mid(s.sel('film','yellow'))
4 D | the brown bottle | s 1 6 14 | O=the small one; D=the back tray | choice size
4 D | how many purple ones | c 0 | O=clips | question:count name-less colour
# ---------------- studio_shelf (T) ----------------
1 T | put the big black flash in the middle basket | s 1 5 16 | | size location:middle | to=s.mid(s.sel('basket',cont=True))
1 T | put the grey tripod in the right basket pls | s 1 10 17 | | location:side abbrev | to=s.right(s.sel('basket',cont=True))
1 T | put both red filters in the white box | s 2 11,13 18 | | quantity:both inside | from=s.sel('filter','red')
1 T | pls put the blue strap in the left basket | s 1 9 15 | | location:side abbrev
1 T | put the cable closest to u in the box | s 1 3 18 | | location:superlative abbrev | from=s.near(s.sel('cable'))
1 T | put all the black cables in the right basket | s 2 1,3 17 | | quantity:all | from=s.sel('cable','black')
1 T | in the second row count 3 from the right n put that one in the middle basket | s 1 8 16 | | location:ordinal location:row run-on abbrev | from=s.nth_right(s.row(2),3)
1 T | put the small white flash in the box | s 1 7 18 | | size inside | from=s.sel('flash','white','small')
1 T | put the grey filter in teh right basket | s 1 12 17 | | typo
1 T | put the middle filter in the left basket | s 1 12 15 | | location:middle inside | from=s.mid(s.sel('filter'))
1 T | put the red strap n the black strap in the right basket | s 2 8,14 17 | | conjunction abbrev
1 T | put the white cable in the middle basket | s 1 2 16 | | plain
1 T | put the leftmost flash in the right basket | s 1 5 17 | | location:superlative | from=s.left(s.sel('flash'))
1 T | put a black flash in the left basket | s 1 5,6 15 | | quantity | from=s.sel('flash','black')
1 T | put the grey cable in the white box thx | s 1 4 18 | | inside abbrev | from=s.sel('cable','grey')
1 T | put the cable on the far left in the white box then the shoot can start | s 1 1 18 | | location:superlative run-on | from=s.left(s.sel('cable'))
1 T | how many flashes r on the table | c 3 | | question:count inside abbrev | count=len(s.sel('flash'))
1 T | whats in the left basket | o 19,20 | | question:what inside | objs=s.inside(15)
1 T | where r the grey cables | o 4,20 | | question:where inside abbrev | objs=s.all('cable','grey')
2 T | put the big white flash in the right basket | s 1 7 17 | O=the small one | size inside
2 T | put the grey tripod in the brown basket | s 1 10 17 | D=the right one | choice destination
2 T | put 3 red filters in the box | s 2 11,13 18 | q=just both then | quantity inside
2 T | put the black cable in the middle basket | s 1 1 16 | O=the one on the left | choice | from=s.left(s.sel('cable','black'))
2 T | put the green strap in the left basket | s 1 9 15 | O=blue sorry | colour correction
2 T | put the middle cable in the right basket | s 1 2 17 | O=the white one | location:middle choice
2 T | put the blue strap in the bin | s 1 9 18 | D=no bin then the white box | echo-replace destination
2 T | put the red filter in the basket on the right | s 1 13 17 | O=the one on the right | choice inside | from=s.right(s.sel('filter','red'))
2 T | put the grey tripod in the black box | s 1 10 18 | D=the white box then | destination correction
2 T | put the middle red filter in the left basket | s 1 11 15 | O=the left one | location:middle choice | from=s.left(s.sel('filter','red'))
2 T | put 4 black flashes in the middle basket | s 2 5,6 16 | q=both | quantity
2 T | put the black flash in the box | s 1 6 18 | O=the small one | choice size
2 T | how many red straps r in the middle basket | c 0 | | question:count inside abbrev
2 T | where is the yellow tripod | o 10 | O=the grey one | question:where colour correction
2 T | put the white strap in the middle basket | s 1 8 16 | O=the red one | colour correction
3 T | put the tripod away | s 1 10 17 | D=right basket | plain
3 T | black cables pls | s 2 1,3 18 | q=both; D=the white box | quantity abbrev
3 T | the big flash | s 1 5 16 | D=middle basket | size
3 T | put the grey filter somewhere | s 1 12 15 | D=left basket | plain
3 T | red filters into the right basket | s 2 11,13 17 | q=both | quantity inside
3 T | the blue one | s 1 9 18 | O=the strap; D=box | name-less
3 T | move the white cable | s 1 2 16 | D=middle basket | plain
3 T | wheres the blue one | o 9 | O=the strap | question:where name-less
3 T | straps 2 the left basekt | s 3 8,9,14 15 | q=all 3 | quantity typo abbrev
3 T | the strap in the back row | s 1 14 17 | D=right basket | location:row | from=[i for i in s.row(s.rows()) if s.o[i]['name']=='strap']
3 T | put the small black flash away | s 1 6 18 | D=white box | size
4 T | the white tripod | s 1 10 16 | O=grey; D=middle basket | colour correction
4 T | flashes in the bucket | s 1 5,6,7 18 | q=one; D=no bucket the box then | quantity echo-replace destination
4 T | the red filter | s 1 11 17 | O=the left one; D=right basket | choice | from=s.left(s.sel('filter','red'))
4 T | the small grey flash | s 1 7 15 | O=white; D=left basket | colour size
4 T | 3 grey cables | s 1 4 17 | q=just the one then; D=right basket | quantity inside
4 T | the middle cable | s 1 4 16 | O=the grey one; D=middle basket | location:middle choice
4 T | the black flash | s 1 5 18 | O=the big one; D=the white box | choice size
4 T | put the green filter away | s 1 12 16 | O=grey; D=middle basket | colour correction
4 T | the strap | s 1 8 15 | O=the red one; D=the left basket | choice
4 T | wheres the yellow one | o 9 | O=the blue strap i mean | question:where name-less colour correction
"""
