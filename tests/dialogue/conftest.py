from __future__ import annotations

from collections.abc import Callable

import pytest

from sortbot import data_dir
from sortbot.dialogue.reply import Reply
from sortbot.dialogue.session import Session
from sortbot.language.base import Language
from sortbot.language.registry import load_language
from sortbot.reasoning.learning import CaseBase
from sortbot.scene import SemanticMap, read_map


@pytest.fixture(scope="session")
def english() -> Language:
    return load_language("en")


@pytest.fixture(scope="session")
def chinese() -> Language:
    return load_language("zh")


@pytest.fixture(scope="session")
def platform_map() -> SemanticMap:
    return read_map(data_dir() / "scenes" / "platform.xml")


SessionFactory = Callable[..., Session]


@pytest.fixture
def session_en(english: Language, platform_map: SemanticMap) -> SessionFactory:
    def make(scene: SemanticMap | None = None, **kw: object) -> Session:
        return Session(scene or platform_map, english, CaseBase.load(english), **kw)  # type: ignore[arg-type]

    return make


@pytest.fixture
def session_zh(chinese: Language, platform_map: SemanticMap) -> SessionFactory:
    def make(scene: SemanticMap | None = None, **kw: object) -> Session:
        return Session(scene or platform_map, chinese, CaseBase.load(chinese), **kw)  # type: ignore[arg-type]

    return make


def talk(make: SessionFactory, *lines: str, **session: object) -> list[Reply]:
    """The replies of one new session (``make(**session)``, e.g. ``scene=``, ``learn=``) to
    ``lines``, said in turn."""
    s = make(**session)
    return [s.step(line) for line in lines]


def moves(reply: Reply) -> tuple[set[int], set[int]]:
    """The objects that ``reply``'s intentions move, and the containers they move them to."""
    return {o for i in reply.intentions for o in i.objects}, {i.to for i in reply.intentions}


def confirmed(replies: list[Reply], objects: set[int], to: int) -> Reply:
    """The last of ``replies``, which confirms moving ``objects`` (in one intention or several)
    into ``to``."""
    last = replies[-1]
    assert last.act == "confirm", [r.text for r in replies]
    assert moves(last) == (objects, {to}), last.text
    return last


# five apples in a line, left to right: 1 big red, 2 small green, 3 small red, 4 small red,
# 5 big green; a basket (6) left, a box (7) right. The two small red ones (3, 4) have no
# middle, the three red ones (1, 3, 4) do.
APPLE_LINE = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="apple" color="red" shape="sphere" x="0.35" y="0.30" z="0.67" size="0.09"/>
  <object id="2" name="apple" color="green" shape="sphere" x="0.35" y="0.15" z="0.66" size="0.065"/>
  <object id="3" name="apple" color="red" shape="sphere" x="0.35" y="0.00" z="0.66" size="0.065"/>
  <object id="4" name="apple" color="red" shape="sphere" x="0.35" y="-0.15" z="0.66" size="0.065"/>
  <object id="5" name="apple" color="green" shape="sphere" x="0.35" y="-0.30" z="0.67" size="0.09"/>
  <object id="6" name="basket" color="brown" shape="box" x="0.45" y="0.55" z="0.65" size="0.24"/>
  <object id="7" name="box" color="white" shape="box" x="0.45" y="-0.55" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def line() -> SemanticMap:
    """The five apples in a line (``APPLE_LINE``)."""
    from sortbot.scene import parse_map

    return parse_map(APPLE_LINE)


#: A shelf: two black pots, big 1 and small 2, lids red 3 / blue 4, and a brown box (10).
POT_SHELF = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="pot" color="black" shape="cylinder" x="0.40" y="0.20" z="0.66" size="0.14"/>
  <object id="2" name="pot" color="black" shape="cylinder" x="0.45" y="-0.05" z="0.62" size="0.06"/>
  <object id="3" name="lid" color="red" shape="box" x="0.50" y="-0.20" z="0.62" size="0.08"/>
  <object id="4" name="lid" color="blue" shape="box" x="0.55" y="0.10" z="0.62" size="0.08"/>
  <object id="10" name="box" color="brown" shape="box" x="0.75" y="0.30" z="0.65" size="0.24"/>
</semantic_map>
"""


@pytest.fixture
def pot_shelf() -> SemanticMap:
    """The shelf of pots and lids (``POT_SHELF``)."""
    from sortbot.scene import parse_map

    return parse_map(POT_SHELF)


#: A desk: pencils red 1 / blue 2, a white eraser 3, a yellow ruler 4, scissors orange 5 /
#: black 6, white glue 7, a green notebook 8; a blue box 9 (left), a red basket 10 (right),
#: a grey tray 11 (back).
DESK_ZH = """<?xml version="1.0" encoding="utf-8"?>
<semantic_map frame="robot">
  <object id="1" name="铅笔" color="红色" shape="box" x="0.30" y="0.20" z="0.64" size="0.15"/>
  <object id="2" name="铅笔" color="蓝色" shape="box" x="0.30" y="0.00" z="0.64" size="0.15"/>
  <object id="3" name="橡皮" color="白色" shape="box" x="0.30" y="-0.20" z="0.64" size="0.05"/>
  <object id="4" name="尺子" color="黄色" shape="box" x="0.45" y="0.20" z="0.64" size="0.20"/>
  <object id="5" name="剪刀" color="橙色" shape="box" x="0.45" y="0.00" z="0.64" size="0.12"/>
  <object id="6" name="剪刀" color="黑色" shape="box" x="0.45" y="-0.20" z="0.64" size="0.12"/>
  <object id="7" name="胶水" color="白色" shape="cylinder" x="0.60" y="0.10" z="0.67" size="0.08"/>
  <object id="8" name="本子" color="绿色" shape="box" x="0.60" y="-0.10" z="0.63" size="0.18"/>
  <object id="9" name="盒子" color="蓝色" shape="box" x="0.40" y="0.55" z="0.65" size="0.24"/>
  <object id="10" name="篮子" color="红色" shape="box" x="0.40" y="-0.55" z="0.65" size="0.26"/>
  <object id="11" name="托盘" color="灰色" shape="box" x="0.80" y="0.00" z="0.65" size="0.26"/>
</semantic_map>
"""


@pytest.fixture(scope="module")
def desk_zh() -> SemanticMap:
    """The Chinese-valued desk (``DESK_ZH``)."""
    from sortbot.scene import parse_map

    return parse_map(DESK_ZH)
