"""Words for the reasoning's outcomes: the guidance functions' questions, mismatch reports,
answers and confirmations, in the session's language."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import replace

from sortbot.dialogue.errors import DialogueError
from sortbot.dialogue.phrases import Phrasebook
from sortbot.dialogue.wording import Depth, Phrase, Side, Wording, wording_for
from sortbot.language.base import Landmark
from sortbot.language.bridge import forms, singulars
from sortbot.language.lexicon import Concept, Lexicon
from sortbot.language.text import is_han
from sortbot.reasoning.belief import TIE, Belief, Thing, tied_first
from sortbot.reasoning.desire import Attr, Change, Desire, ObjectSpec
from sortbot.reasoning.interaction import Assessment, robot_chose_objects, without_location
from sortbot.reasoning.matching import excluding, landmark_things, object_pool, sum_expobj

#: Replies that name the containers in view (with none in view they say so instead).
_ABOUT_CONTAINERS = frozenset(
    {
        "ask_destination",
        "ask_des_name",
        "ask_des_location",
        "ask_container",
        "mm_dest_none",
        "mm_dest_location",
        "mm_dest_attr",
        "mm_place_none",
    }
)


class Renderer:
    def __init__(self, lang: str, book: Phrasebook, wording: Wording, lexicon: Lexicon) -> None:
        self.lang = lang
        self.book = book
        self.w = wording
        self.lexicon = lexicon
        #: each name the user has called by a word of its own (potato: 马铃薯), for replies
        self._heard: dict[str, str] = {}
        #: the scene's names: they choose the sense a name of several is worded in
        self._scene: tuple[str, ...] = ()

    def scene(self, names: Iterable[str]) -> None:
        """Take the scene's names (a chip among resistors is worded 芯片, among crackers 薯片)."""
        self._scene = tuple(sorted(names))

    def name_word(self, name: str) -> str:
        """The lexicon's word for a scene name in this language, in the scene's sense."""
        return self.lexicon.word("names", name, self.lang, self._scene)

    @classmethod
    def load(cls, lang: str, lexicon: Lexicon, book: Phrasebook | None = None) -> Renderer:
        """The renderer of a language, with its phrasebook from ``sortbot/data/phrases``."""
        return cls(lang, book or Phrasebook.load(lang), wording_for(lang, lexicon), lexicon)

    # -- noun phrases -------------------------------------------------------------------------
    def spec_phrase(
        self,
        spec: ObjectSpec,
        count: int | str | None,
        definite: bool = False,
        noun: str | None = None,
    ) -> str:
        name = spec.name
        if spec.names and len(spec.names) > 1 and spec.word:
            name = self._singular(spec.word)
        noun = noun or self.said_noun(spec)
        near = self.near(spec)
        return self.w.np(
            Phrase(name, spec.color, spec.size, spec.place_key, noun=noun, near=near),
            count,
            definite,
        )

    def _singular(self, word: str) -> str:
        """The user's word for several names as its singular, which the wording makes plural
        again ("plants" -> "plant": "six plants", never "six plantses"); the word itself when it
        is no plural the wording makes."""
        found = [s for s in singulars(word) if self.w.plural(s) == word]
        return min(found, key=len) if found else word

    def measure(self, spec: ObjectSpec | None) -> str:
        """The measure word counting what ``spec`` names (你要抓几根香蕉); 个's for nothing named."""
        if spec is None or not spec.name:
            return self.w.measure(Phrase(None, None, None, None))
        name = spec.word if spec.names and len(spec.names) > 1 and spec.word else spec.name
        return self.w.measure(Phrase(name, None, None, None, noun=self.said_noun(spec)))

    def said_noun(self, spec: ObjectSpec) -> str | None:
        """The user's own word for what ``spec`` names when it is one of this language's
        words for it (马铃薯, not the lexicon's first word 土豆; 桶子, not 垃圾桶), or the word
        they called it by before: a reply names a thing as the user does. ``None`` for a word
        that says more (青苹果) or other."""
        word, name = spec.word, spec.name
        if not name or (spec.names and len(spec.names) > 1):
            return None
        concepts = self.lexicon.lookup(word, self.lang, "names") if word else ()
        if word and (
            any(c.key == name for c in concepts)
            or self._same_sense(word, name)
            or self._kind_of(concepts, name)
        ):
            return word
        for base in singulars(word or ""):  # "rolls" for the map's rolls (a bread), not "breads"
            if any(c.key == name for c in self.lexicon.lookup(base, self.lang, "names")):
                return base
        return self._heard.get(name)

    def _kind_of(self, concepts: tuple[Concept, ...], name: str) -> bool:
        """The user's word is the lexicon's for a kind of ``name`` (胡椒磨 "pepper mill" for a
        map's mills, 化妆棉 "cotton pad" for its pads): the thing is called as the user knows it,
        not by another sense of the map's word (制造厂 "mill", 印台 "ink pad")."""
        bridge = self.lexicon.bridge
        english = tuple(w for c in concepts for w in c.words.get("en", ()))
        return bridge is not None and bool(english) and bool(bridge.names_glossed(english, [name]))

    def _same_sense(self, word: str, name: str) -> bool:
        """CC-CEDICT's main sense of the Chinese ``word`` is the thing ``name`` is (高丽菜
        "cabbage" for a map's 卷心菜 or "cabbage"; 芭乐 "guava" for 番石榴 "guava (fruit)"),
        whole: 红辣椒 "hot red pepper" says more than "pepper"."""
        bridge = self.lexicon.bridge
        if bridge is None or not is_han(word):
            return False
        said = bridge.glosses(word)[:1]
        if not said:
            return False
        if is_han(name):
            return said == bridge.glosses(name)[:1]
        concept = self.lexicon.concept("names", name)
        english = (name, *(concept.words.get("en", ()) if concept else ()))
        return any(said[0] in forms(w) for w in english)

    def heard(self, *said: ObjectSpec) -> None:
        """Remember the user's own word for each thing ``said`` names (see :meth:`said_noun`),
        so that later replies, listings too, keep it."""
        for spec in said:
            word = self.said_noun(spec)
            if word is not None and spec.name is not None:
                self._heard[spec.name] = word

    def chosen_phrase(self, spec: ObjectSpec, things: Sequence[Thing]) -> str:
        """What is about to be moved, by what was said, with the kind the things are when the
        words named none ("the orange one": "an orange", not "an orange object") and the
        map's own word for them ("mugs", not "cups")."""
        kinds = {t.name for t in things}
        nouns = {self.noun(t) for t in things}
        if len(kinds) != 1 or len(nouns) != 1:
            return self.spec_phrase(spec, len(things))
        (kind,), (noun,) = kinds, nouns
        unnamed = spec.name is None or (len(spec.names) > 1 and kind in spec.names)
        if unnamed or spec.name == kind:
            spec = replace(spec, name=kind, names=frozenset({kind}), word=None)
        own = noun if spec.name == kind else None
        return self.spec_phrase(spec, len(things), noun=own)

    def near(self, spec: ObjectSpec) -> str | None:
        """Where the spec stands to its landmark, in words ("next to the blue cup")."""
        lm = spec.near
        if lm is None:
            return None
        if lm.second is not None:
            return self.book.say(
                f"rel_{lm.relation}_two",
                landmark=self.landmark(lm.what),
                second=self.landmark(lm.second),
            )
        pair = lm.relation == "between"  # "between the two apples"
        return self.book.say(f"rel_{lm.relation}", landmark=self.landmark(lm.what, pair))

    def landmark(self, what: ObjectSpec, pair: bool = False) -> str:
        """A landmark by the user's description ("the blue cup", "the two apples"; the user's
        own word when the scene has no such thing)."""
        if what.unknown_name:
            return self.book.say("the", np=what.unknown_name)
        plain = replace(what, near=None)
        return self.book.say("the", np=self.spec_phrase(plain, 2 if pair else 0))

    def things(self, things: Sequence[Thing]) -> str:
        """``a big red apple, two small red apples, and two small green apples``."""

        key = self._group
        groups: Counter[tuple[str, str | None, str | None, str]] = Counter(map(key, things))
        order = sorted(groups, key=lambda g: min(t.id for t in things if key(t) == g))
        parts = [self.w.np(Phrase(n, c, s, noun=w), groups[(n, c, s, w)]) for n, c, s, w in order]
        return self.w.join(parts, self.book.say("list_last"))

    def be(self, count: int) -> str:
        return self.w.be(count)

    def be_list(self, things: Sequence[Thing]) -> str:
        """The copula agreeing with the first group :meth:`things` lists ("there is a big red
        apple and two small ones")."""
        if not things:
            return self.w.be(0)
        groups = Counter(map(self._group, things))
        first = min(groups, key=lambda g: min(t.id for t in things if self._group(t) == g))
        return self.w.be(groups[first])

    def _group(self, t: Thing) -> tuple[str, str | None, str | None, str]:
        return (t.name, t.color, t.size_class, self.noun(t))

    def container_list(self, containers: Sequence[Thing], belief: Belief) -> str:
        """The containers as a statement lists them ("the left basket and the right one")."""
        return self.w.join(
            [self.container(c, belief) for c in containers], self.book.say("list_last")
        )

    def container(self, thing: Thing, belief: Belief, spec: ObjectSpec | None = None) -> str:
        """``the right basket`` / ``右边的篮子``: a container by its place among the others."""
        simple = (
            spec is not None
            and spec.location is not None
            and spec.rank is None
            and spec.row is None
            and spec.also is None
        )
        if simple and spec is not None:
            return self.w.container(self.noun(thing), spec.location)
        peers = [c for c in belief.containers if c.name == thing.name]
        return self.w.container(self.noun(thing), place_among(thing, peers))

    def noun(self, thing: Thing) -> str:
        """The user's word for the thing's kind (:meth:`heard`), else the map's own word when
        it is a word of this language for the thing ("crate")."""
        if thing.name in self._heard:
            return self._heard[thing.name]
        raw = thing.label
        concepts = self.lexicon.lookup(raw, self.lang, "names") if raw != thing.name else ()
        if any(c.key == thing.name for c in concepts):
            return raw
        return self.name_word(thing.name)

    @staticmethod
    def relative_location(thing: Thing, belief: Belief) -> str | None:
        """Left/right/middle of a container among the containers of its name, or front/back/
        middle when they stand one behind the other (two boxes both on the left): along the
        axis they spread over most, and only a place no other one shares."""
        return _end_among(thing, [c for c in belief.containers if c.name == thing.name])

    def container_options(self, containers: Sequence[Thing], belief: Belief) -> str:
        return self.w.choices([self.container(c, belief) for c in containers])

    def side(self, thing: Thing, belief: Belief, coords: bool = True) -> str:
        """Where on the platform: ``front left`` etc., relative to the platform's objects."""
        items = belief.on_platform() or belief.items
        mid_x = sorted(t.xyz[0] for t in items)[len(items) // 2] if items else thing.xyz[0]
        x, y = thing.xyz[0], thing.xyz[1]
        lr: Side = "left" if y > 0.03 else "right" if y < -0.03 else "middle"
        fb: Depth = "front" if x < mid_x - 0.03 else "back" if x > mid_x + 0.03 else ""
        return self.w.side(fb, lr, x if coords else None, y if coords else None)

    def choices(self, things: Sequence[Thing], belief: Belief) -> list[str]:
        """Each thing by kind and place. Those that would read the same ("both at the front
        right") are told by where they stand among themselves ("the one on the left"), else
        with coordinates."""
        plain = [self.choice(t, belief) for t in things]
        if len(set(plain)) == len(plain):
            return plain
        told = []
        for t, p in zip(things, plain, strict=True):
            same = [u for u, q in zip(things, plain, strict=True) if q == p]
            where = place_among(t, same) if len(same) > 1 else None
            told.append(self.choice(t, belief, among=where) if where else p)
        if len(set(told)) == len(told):
            return told
        return [self.choice(t, belief, coords=True) for t in things]

    def choice(
        self, thing: Thing, belief: Belief, coords: bool = False, among: str | None = None
    ) -> str:
        """One object named by its kind and its place (on the platform, or ``among`` the
        others offered with it), as one of several choices."""
        spec = ObjectSpec(name=thing.name, color=thing.color, size=thing.size_class)
        return self.book.say(
            "choice_at",
            object=self.spec_phrase(spec, 0, noun=self.noun(thing)),
            side=self.w.location(among) if among else self.side(thing, belief, coords),
        )

    def value(self, attr: Attr, value: str) -> str:
        """A slot value in words ("two", "green", "on the left")."""
        if attr == "qty":
            return self.w.number(int(value)) if value.isdigit() else self.book.say("all")
        if attr == "location" and (" " in value or "#" in value or ":" in value):
            return self.w.location(value)  # a place that combines: "second from the left"
        kind = {"color": "colors", "size": "sizes", "name": "names", "location": "locations"}
        return self.lexicon.word(kind[attr], value, self.lang)

    def changes(self, changes: Sequence[Change], obj: ObjectSpec | None = None) -> str:
        """ "Got it: two instead of three."; a number changed while the objects are described
        by their colour or size (``obj``, what is now meant) names them: "two yellow cans
        instead of three cans" (not "two instead of three", which says less than was meant)."""
        if not changes:
            return ""
        c = changes[-1]
        new, old = self.value(c.attr, c.new), self.value(c.attr, c.old)
        described = obj is not None and (obj.color is not None or obj.size is not None)
        if c.attr == "qty" and described and obj is not None and (obj.name or obj.names):
            kind = ObjectSpec(name=obj.name, names=obj.names, word=obj.word)
            new = self.spec_phrase(obj, _count(c.new))
            old = self.spec_phrase(kind, _count(c.old))
        text = self.book.say("changed", new=new, old=old)
        return text + self.w.sentence_gap

    # -- outcomes -----------------------------------------------------------------------------
    def outcome(self, o: Assessment, belief: Belief, together: bool = False) -> str:
        """What the robot says of an assessment; ``together``: the desire is one part of a
        request whose other parts go where it goes ("the comb and the razor": "where are you
        going to put them?")."""
        d = o.desire
        say = self.book.say
        one = not together and (d.qty == 1 or (d.qty == "all" and len(o.objects) == 1))
        them = say("it") if one else say("them")
        if o.key in _ABOUT_CONTAINERS and not belief.containers:
            seen = belief.items
            if not seen:
                return say("see_nothing")
            return say("no_container", them=them, be=self.be_list(seen), seen=self.things(seen))
        if o.key == "ask_qty":
            return say(
                "ask_qty", objects=self.spec_phrase(d.obj, None), measure=self.measure(d.obj)
            )
        if o.key in ("ask_destination", "ask_object", "ask_question", "ask_subject", "ask_task"):
            return say(o.key, them=them)
        if o.key in ("ask_container", "mm_place_none", "inform_count_no_place"):
            return self._asked_place(o, belief)
        if o.key in ("ask_des_location", "ask_des_name"):
            return self._which_container(o, belief)
        if o.key in ("mm_none", "inform_where_none", "mm_landmark_none"):
            return self._none(d.obj, belief, o)
        if o.key == "mm_few":
            n = len(o.fitting)
            return say(
                "mm_few",
                objects=self.spec_phrase(d.obj, None),
                be=self.be_list(o.fitting) if n else self.be(0),
                available=self.things(o.fitting) if n else self.w.number(0),
            )
        if o.key in ("mm_many", "ask_which_or_qty"):
            # which one(s)? - or, of a kind said with no number, which one or how many?
            # (柚子和椰子: 个 counts things of several kinds)
            measure = self.measure(d.obj if len({t.name for t in o.fitting}) == 1 else None)
            return say(
                o.key,
                be=self.be_list(o.fitting),
                available=self.things(o.fitting),
                one=self.w.which(d.qty == 1 or o.key != "mm_many", measure),
                more=say("more_both" if len(o.fitting) == 2 else "more_count", measure=measure),
            )
        if o.key == "mm_location":
            spec = ObjectSpec(d.obj.name, word=d.obj.word, color=d.obj.color, size=d.obj.size)
            loc = self.w.location(d.obj.place_key or "")
            if len(o.fitting) > 1:
                # the place does not single them out (a tie, a rank past the end)
                return say(
                    "mm_location_tie",
                    object=self.spec_phrase(spec, 0),
                    measure=self.measure(spec),
                    location=loc,
                    choices=self.w.choices(self.choices(tied_choices(o.fitting, d.obj), belief)),
                )
            return say(
                "mm_location",
                object=self.spec_phrase(spec, 0),
                location=loc,
                measure=self.measure(spec),
            )
        if o.key == "mm_dest_attr":
            wanted = ObjectSpec(
                name=d.dest.name, word=d.dest.word, color=d.dest.color, size=d.dest.size
            )
            return say(
                "mm_dest_attr",
                wanted=self.spec_phrase(wanted, 0),
                be=self.be_list(o.fitting),
                available=self.things(o.fitting),
            )
        if o.key == "mm_dest_none":
            spec = d.dest if d.topic == "sort" else (d.location or ObjectSpec())
            word = spec.unknown_name or spec.word or spec.name or ""
            word = self.name_word(word) if spec.name == word else word
            return say(
                "mm_dest_none",
                word=word,
                them=them,
                options=self.container_options(belief.containers, belief),
            )
        if o.key == "mm_dest_location":
            spec = d.dest if d.topic == "sort" else (d.location or ObjectSpec())
            pool = o.fitting or belief.containers
            noun = self.name_word(pool[0].name) if pool else ""
            return say(
                "mm_dest_location",
                container=noun,
                location=self.w.location(spec.place_key or ""),
                be=self.be(len(pool)),
                options=self.container_list(pool, belief),
            )
        if o.key == "confirm":
            if o.destination is None:
                raise DialogueError("a complete assessment names its destination")
            return self._picked(o, belief) + say(
                "confirm",
                objects=self._objects(o, belief),
                them=them,
                destination=self.container(o.destination, belief, d.dest),
            )
        if o.key == "inform_count":
            return self._count(o, belief)
        if o.key == "inform_list":
            return self._listing(o, belief)
        if o.key in ("inform_where", "where_which"):
            return self._where(o, belief)
        return say(o.key)

    def task(self, o: Assessment, belief: Belief) -> str:
        """One task of several confirmed together: "grab X and put it into Y"."""
        d = o.desire
        if o.destination is None:
            raise DialogueError("a task to confirm names its destination")
        if o.key == "undo":  # "take the pear out of the left basket and put it back …"
            many = len(o.objects) > 1
            return self.book.say(
                "undo_task",
                objects=self.things(o.objects),
                container=self.container(o.destination, belief),
                them=self.book.say("them" if many else "it"),
                they_were=self.book.say("they_were" if many else "it_was"),
            )
        return self.book.say(
            "task",
            objects=self._objects(o, belief),
            them=self.book.say("them") if len(o.objects) > 1 else self.book.say("it"),
            destination=self.container(o.destination, belief, d.dest),
        )

    def _asked_place(self, o: Assessment, belief: Belief) -> str:
        """A question's container that is not here, or not yet told ("which one: ...")."""
        place = o.desire.location or ObjectSpec()
        word = place.unknown_name or place.word or place.name or ""
        if not place.unknown_name and place.name and (place.color or place.size):
            # "in the green tray" with a red tray: no green tray, not "no tray"
            word = self.spec_phrase(replace(place, location=None), 0)
        return self.book.say(
            o.key,
            word=word,
            be=self.be(len(o.fitting)),
            options=self.container_options(o.fitting, belief)
            if o.key == "ask_container"
            else self.container_list(o.fitting, belief),
        )

    def _which_container(self, o: Assessment, belief: Belief) -> str:
        """ "Which basket: the left basket or the right basket?" """
        d = o.desire
        place = d.dest if d.topic == "sort" else (d.location or ObjectSpec())
        kinds = place.named  # (a word of two kinds here: 桶, a bin or a bucket)
        named = tuple(c for c in belief.containers if not place.name or c.name in kinds)
        # "the green basket" of two green ones, "the white one" of a white basket and a white
        # bowl: the choice is between those two
        colored = tuple(c for c in named if place.color and c.color == place.color)
        pool = o.choices or colored or named or belief.containers
        if o.dest_out is not None:  # "the basket that isn't green"
            pool = excluding(pool, o.dest_out, belief.things) or pool
        options = self.container_options(pool, belief)
        if len({c.name for c in pool}) > 1:
            return self.book.say("ask_container", options=options)  # not "which box: the bowl"
        noun = self.name_word(pool[0].name) if pool else ""
        return self.book.say(o.key, container=noun, options=options)

    def _objects(self, o: Assessment, belief: Belief) -> str:
        """The objects of a complete desire, and the container they are taken from when they
        all lie in one ("a red pen from the bin"): the user hears that it is not one on the
        table."""
        said = self._objects_said(o, belief)
        inside = {t.inside for t in o.objects}
        box = next((t for t in belief.things if inside == {t.id}), None)
        if box is None:
            return said
        return self.book.say("from_container", objects=said, container=self.container(box, belief))

    def _objects_said(self, o: Assessment, belief: Belief) -> str:
        """The objects of a complete desire, with what an exclusion leaves out."""
        d = o.desire
        if _named_each(d.obj) and not d.exclude and o.objects:
            return self.things(o.objects)  # "the lemon and the banana": each by its name
        if d.exclude is not None and d.exclude.thing is not None and o.objects:
            return self.things(o.objects)  # "… and the others": the others one by one
        if d.exclude is None or d.exclude.empty or o.dest_out is not None or _moot(d):
            return self.chosen_phrase(d.obj, o.objects)  # ("not in the left basket": the
            # destination then says where they go)
        phrase = self.spec_phrase(d.obj, "all" if d.qty == "all" else len(o.objects))
        parts = []
        for ex in (d.exclude, *d.exclude.besides):
            named = ex if ex.name else replace(ex, name=d.obj.name, names=d.obj.names)
            # a place leaves out the one it picks ("except the leftmost one"), a description all
            pool = object_pool(belief, named)  # (the container it is in, when said)
            one = named.location or len(sum_expobj(pool, named, belief.things)) == 1
            part = self.spec_phrase(named, 1 if one else None, definite=True)
            if ex.within is not None:  # "not the one in the tray": said with where it is
                where = self.spec_phrase(ex.within, 1, definite=True)
                part = self.book.say("from_container", objects=part, container=where)
            parts.append(part)
        left_out = self.w.join(parts, self.book.say("list_last"))
        return self.book.say("except", objects=phrase, excluded=left_out)

    def _place(self, o: Assessment, belief: Belief) -> str:
        near = self.near(o.desire.obj)
        if near is not None and o.container is None:
            return self.book.say("place_landmark", near=near)  # "nothing next to the bowl"
        if o.container is not None:
            return self.book.say("place_container", container=self.container(o.container, belief))
        return self.book.say("place_platform")

    def _none(self, spec: ObjectSpec, belief: Belief, o: Assessment) -> str:
        if o.landmark is not None:
            return self._no_landmark(o, belief)
        pool = belief.on_platform()
        if spec.unknown_name:
            return self.book.say(
                "mm_unknown_name",
                word=spec.unknown_name,
                be=self.be_list(pool),
                alternatives=self.things(pool),
            )
        alternatives = tuple(t for t in pool if spec.name is None or t.name in spec.named)
        if spec.name is not None and spec.color is not None and "Obj_name" in o.slots:
            # "no silver sticker, but … and a silver glitter": the colour may be right, the name off
            alternatives += tuple(
                t for t in pool if t.name not in spec.named and spec.color in (t.color, t.hue)
            )
        if alternatives:
            return self.book.say(
                "mm_none_alternatives",
                object=self.spec_phrase(spec, 0),
                be=self.be_list(alternatives),
                alternatives=self.things(alternatives),
            )
        return self.book.say("mm_none", object=self.spec_phrase(spec, 0))

    def _picked(self, o: Assessment, belief: Belief) -> str:
        """ "Any of them": which ones the robot chose, by kind and place ("I'll take the small
        red apple at the front left.")."""
        if not robot_chose_objects(o):
            return ""
        chosen = self.w.join(self.choices(o.objects, belief), self.book.say("list_last"))
        return self.book.say("picked", choice=chosen) + self.w.sentence_gap

    def _no_landmark(self, o: Assessment, belief: Belief) -> str:
        """ "I don't see the kettle here. Which pear do you mean?" (the end of "between" that
        is not there)."""
        lm = o.landmark
        if lm is None:
            raise DialogueError("a missing landmark is reported with the landmark")
        found = lm.second is not None and self._seen(lm.what, belief)
        missing = lm.second if found and lm.second is not None else lm.what
        return self.book.say(
            "mm_landmark_none",
            landmark=self.landmark(missing, lm.relation == "between" and lm.second is None),
            object=self.spec_phrase(replace(o.desire.obj, near=None), 0),
            measure=self.measure(o.desire.obj),
        )

    @staticmethod
    def _seen(what: ObjectSpec, belief: Belief) -> bool:
        return bool(landmark_things(belief.things, Landmark("beside", what))[0])

    def _count(self, o: Assessment, belief: Belief) -> str:
        spec = o.desire.obj
        if not o.objects:
            return self.book.say(
                "inform_count_none",
                objects=self.spec_phrase(
                    ObjectSpec(
                        name=spec.name or spec.word,
                        word=spec.word,
                        color=spec.color,
                        size=spec.size,
                        # "no black ones at the front": the place counted in is said
                        location=spec.location,
                        also=spec.also,
                        rank=spec.rank,
                        row=spec.row,
                        row_rank=spec.row_rank,
                    )
                    if not spec.unknown_name
                    else ObjectSpec(name=spec.unknown_name),
                    None,
                ),
                place=self._place(o, belief),
            )
        listed = spec.empty or _named_each(spec)  # "lemons and limes": each kind by its name
        counted = (
            self.things(o.objects)
            if listed
            else self.spec_phrase(without_location(spec), len(o.objects))
        )
        be = self.be_list(o.objects) if listed else self.be(len(o.objects))
        if spec.near is not None and not listed:
            # "there are two plums next to the can" / 罐子旁边有两个李子
            counted = self.spec_phrase(replace(without_location(spec), near=None), len(o.objects))
            near = self.book.say("place_landmark", near=self.near(spec))
            return self.book.say("inform_count_at", be=be, counted=counted, place=near)
        return self.book.say("inform_count", be=be, counted=counted)

    def _listing(self, o: Assessment, belief: Belief) -> str:
        if not o.objects:
            return self.book.say("inform_empty", place=self._place(o, belief))
        return self.book.say(
            "inform_list",
            be=self.be_list(o.objects),
            listing=self.things(o.objects),
            place=self._place(o, belief),
        )

    def _where(self, o: Assessment, belief: Belief) -> str:
        parts = []
        for t in o.objects:
            where = (
                self.book.say(
                    "where_container", container=self.container(belief.get(t.inside), belief)
                )
                if t.inside is not None
                else self.book.say("where_platform", side=self.side(t, belief))
            )
            parts.append(where)
        spec = o.desire.obj
        if len(spec.names) > 1 and not spec.word and len({t.name for t in o.objects}) > 1:
            # 柠檬和墨鱼在哪里: several kinds said each by its name, counted as things
            spec = replace(spec, name=None, names=frozenset())
        if len(o.objects) > 1:
            # "where is the yellow one?" with several: how many, then each one as a list item
            items = [
                self.book.say("where_item", object=self.things([t]), where=w)
                for t, w in zip(o.objects, parts, strict=True)
            ]
            return self.book.say(
                "inform_where_several" if o.key == "where_which" else "inform_where_all",
                count=self.w.number(len(o.objects)),
                measure=self.measure(spec if not without_location(spec).empty else None),
                objects=self.spec_phrase(without_location(spec), None),
                items=self.w.join(items, self.book.say("list_last")),
            )
        obj = self.spec_phrase(without_location(spec), len(o.objects), definite=True)
        obj = self.w.capital(obj)
        return self.book.say(
            "inform_where",
            Object=obj,
            **{"is": self.be(len(o.objects))},
            where=self.w.join(parts, self.book.say("list_last")),
        )


def _named_each(spec: ObjectSpec) -> bool:
    """A phrase naming several kinds one by one ("the lemon and the banana"), not a category."""
    return len(spec.names) > 1 and not spec.word and spec.name in spec.names


def _moot(d: Desire) -> bool:
    """An exclusion the objects' own description already rules out (不是橙色的，是红色的: a
    colour or size withdrawn and replaced): saying it would only confuse ("all but the orange
    cups: a red cup")."""
    ex, obj = d.exclude, d.obj
    if ex is None or ex.name or ex.names or ex.placed or ex.near is not None:
        return False
    told = [(a, b) for a, b in ((ex.color, obj.color), (ex.size, obj.size)) if a is not None]
    return bool(told) and all(b is not None and a != b for a, b in told)


def tied_choices(fitting: tuple[Thing, ...], spec: ObjectSpec) -> tuple[Thing, ...]:
    """The choices "I cannot tell which … is on the left" lists (at most four)."""
    return _tied(fitting, spec)[:4]


def _tied(fitting: tuple[Thing, ...], spec: ObjectSpec) -> tuple[Thing, ...]:
    """The things a superlative place could not tell apart ("the rightmost" with two at the
    right end): those sharing the first place along it; else all that fit."""
    if spec.location is None or spec.also is not None or spec.rank not in (None, 1):
        return fitting
    return tied_first(fitting, spec.location) or fitting


def _count(value: str) -> int | str:
    """A quantity slot value as a count for a noun phrase ("2" -> 2, "all" stays)."""
    return int(value) if value.isdigit() else value


def _end_among(thing: Thing, peers: Sequence[Thing]) -> str | None:
    """Left/right (or back/front) end, or the middle of three, of ``thing`` among ``peers``:
    along the axis they spread over most, and only a place no other one shares."""
    if len(peers) < 2:
        return None
    spread = {
        axis: max(c.xyz[axis] for c in peers) - min(c.xyz[axis] for c in peers) for axis in (0, 1)
    }
    axis = 1 if spread[1] >= spread[0] else 0
    ends = ("left", "right") if axis == 1 else ("back", "front")  # largest first
    ordered = sorted(peers, key=lambda c: -c.xyz[axis])
    at = [c.xyz[axis] for c in ordered]
    k = next(i for i, c in enumerate(ordered) if c.id == thing.id)
    apart = all(abs(at[k] - at[j]) >= TIE for j in range(len(at)) if j != k)
    if not apart:
        return None
    if k == 0:
        return ends[0]
    if k == len(ordered) - 1:
        return ends[1]
    return "middle" if len(peers) == 3 else None


def place_among(thing: Thing, peers: Sequence[Thing]) -> str | None:
    """Where ``thing`` stands among ``peers`` (itself one of them), as a place key no other
    one shares: an end along the axis they spread over (:func:`_end_among`), else a corner
    of their group ("back left": four bins in a square), else ``None``."""
    end = _end_among(thing, peers)
    if end is not None or len(peers) < 2:
        return end

    def corner(t: Thing) -> str | None:
        mid_x = sum(c.xyz[0] for c in peers) / len(peers)
        mid_y = sum(c.xyz[1] for c in peers) / len(peers)
        x, y = t.xyz[0], t.xyz[1]
        fb = "back" if x > mid_x + TIE else "front" if x < mid_x - TIE else None
        lr = "left" if y > mid_y + TIE else "right" if y < mid_y - TIE else None
        return f"{fb} {lr}" if fb and lr else None

    mine = corner(thing)
    if mine is None or any(corner(c) == mine for c in peers if c.id != thing.id):
        return None
    return mine
