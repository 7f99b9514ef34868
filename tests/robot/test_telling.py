"""The robot's report after acting (its wording through the phrasebooks) and the reasons of
every outcome kind, without the simulator."""

from __future__ import annotations

import os

import pytest

pytest.importorskip(
    "numba", reason="sortbot.robot needs the 'perception' extra: bash scripts/setup.sh"
)
pytest.importorskip("pybullet", reason="sortbot.robot needs the 'sim' extra: bash scripts/setup.sh")

from sortbot import data_dir
from sortbot.control.outcome import OUTCOME_KINDS, ObjectOutcome, Outcome, OutcomeKind
from sortbot.dialogue.phrases import Phrasebook
from sortbot.dialogue.render import Renderer
from sortbot.language.lexicon import Lexicon
from sortbot.reasoning.belief import build_belief
from sortbot.reasoning.intention import Intention
from sortbot.robot.look import match_to_world
from sortbot.robot.telling import REASONS, reason, tell
from sortbot.scene import SceneObject, SemanticMap, read_map

PLATFORM = read_map(data_dir() / "scenes" / "platform.xml")
IDENTITY = {o.id: o.id for o in PLATFORM}


def _outcome(*objects: ObjectOutcome, disturbed: tuple[int, ...] = ()) -> Outcome:
    intention = Intention("sort", tuple(o.object_id for o in objects), 7, ())
    return Outcome(intention, objects, disturbed)


def _placed(oid: int) -> ObjectOutcome:
    return ObjectOutcome(oid, True, 7, None, f"object {oid} is in 7")


def _failed(oid: int, kind: OutcomeKind, message: str = "raw message") -> ObjectOutcome:
    return ObjectOutcome(oid, False, None, kind, message)


@pytest.fixture(scope="module", params=["en", "zh"])
def render(request: pytest.FixtureRequest) -> Renderer:
    return Renderer.load(request.param, Lexicon.load())


def _belief(render: Renderer):  # type: ignore[no-untyped-def]
    return build_belief(PLATFORM, render.lexicon, {"basket"})


def test_every_outcome_kind_has_a_wording_entry() -> None:
    # The reasons table is keyed by the typed kinds; no kind is forgotten, none is invented.
    assert set(REASONS) == set(OUTCOME_KINDS)
    assert len(OUTCOME_KINDS) == len(set(OUTCOME_KINDS))
    assert {"slipped_grasp", "misplaced", "not_attempted"} <= set(OUTCOME_KINDS)
    assert "slipped" not in OUTCOME_KINDS


@pytest.mark.parametrize("lang", ["en", "zh"])
def test_every_reason_key_is_in_the_phrasebook(lang: str) -> None:
    book = Phrasebook.load(lang)
    for kind, key in REASONS.items():
        if key is not None:
            assert book.say(key), kind


def test_a_slipped_grasp_is_told_in_words_not_the_raw_message(render: Renderer) -> None:
    told = reason("slipped_grasp", "grasp: nothing between the fingers", render)
    assert told == render.book.say("reason_slipped")
    assert "fingers" not in told


def test_a_kind_without_wording_tells_the_failure_message(render: Renderer) -> None:
    assert reason("fault", "joint2 (node 2) drive fault", render) == "joint2 (node 2) drive fault"


def test_done_names_what_is_where() -> None:
    render = Renderer.load("en", Lexicon.load())
    text = tell(_outcome(_placed(4), _placed(5)), _belief(render), render, IDENTITY)
    assert text == "done: two small green apples are in the right basket"


def test_one_object_placed_agrees_in_number() -> None:
    render = Renderer.load("en", Lexicon.load())
    text = tell(_outcome(_placed(1)), _belief(render), render, IDENTITY)
    assert text == "done: a big red apple is in the right basket"


def test_chinese_report() -> None:
    render = Renderer.load("zh", Lexicon.load())
    text = tell(_outcome(_placed(4), _placed(5)), _belief(render), render, IDENTITY)
    assert text.startswith("完成：") and text.endswith("在右边的篮子里")


def test_a_partial_failure_is_failed_with_the_reason_and_skips_what_was_not_tried() -> None:
    render = Renderer.load("en", Lexicon.load())
    outcome = _outcome(_placed(4), _failed(5, "unreachable"), _failed(2, "not_attempted"))
    text = tell(outcome, _belief(render), render, IDENTITY)
    assert text == (
        "failed: a small green apple is in the right basket; "
        "a small green apple: it is out of my reach"
    )


def test_disturbed_objects_are_counted() -> None:
    render = Renderer.load("en", Lexicon.load())
    text = tell(_outcome(_placed(4), disturbed=(1, 2)), _belief(render), render, IDENTITY)
    assert text == "failed: a small green apple is in the right basket; moved out of place: 2"


def test_an_object_perception_did_not_see_is_named_by_its_id() -> None:
    render = Renderer.load("en", Lexicon.load())
    text = tell(_outcome(_failed(5, "collision")), _belief(render), render, {7: 7})
    assert text == "failed: 5: every path I found would hit something"


def test_matching_pairs_closest_first_within_the_radius() -> None:
    def obj(i: int, x: float, y: float) -> SceneObject:
        return SceneObject(i, "apple", "red", "sphere", x, y, 0.66, 0.07)

    world = SemanticMap((obj(1, 0.40, 0.0), obj(2, 0.50, 0.0)))
    seen = SemanticMap((obj(11, 0.49, 0.0), obj(12, 0.41, 0.0), obj(13, 0.80, 0.0)))
    assert match_to_world(seen, world) == {11: 2, 12: 1}  # 13 has no twin within 6 cm


@pytest.mark.slow
def test_a_kind_no_one_emits_is_a_type_error() -> None:
    # What went wrong before: the report's table used "slipped", control emits "slipped_grasp".
    api = pytest.importorskip("mypy.api", reason="mypy is in the 'dev' extra")
    code = (
        "from collections.abc import Mapping\n"
        "from sortbot.control.outcome import OutcomeKind\n"
        "ok: Mapping[OutcomeKind, str] = {'slipped_grasp': 'reason_slipped'}\n"
        "bad: Mapping[OutcomeKind, str] = {'slipped': 'reason_slipped'}\n"
    )
    # Only this snippet (the project's configuration names the files to check).
    out, _, status = api.run(
        ["--config-file", os.devnull, "--strict", "--no-error-summary", "-c", code]
    )
    assert status == 1
    (line,) = out.splitlines()
    assert "<string>:4:" in line and "slipped" in line
