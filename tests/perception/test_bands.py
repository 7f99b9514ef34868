"""The size bands each class is modelled at, and which of a class's models a cluster poses."""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from types import SimpleNamespace
from typing import cast

import numpy as np
import pytest

from sortbot.perception.bands import CONTAINER_RATIO, MAX_GAP, MAX_RATIO, class_bands
from sortbot.perception.config import PerceptionConfig
from sortbot.perception.context import Context
from sortbot.perception.geometry import Extent
from sortbot.perception.models import ObjectModel
from sortbot.perception.recognise import _bands_posed, _chosen, _first_posed, _shortlist
from sortbot.perception.records import Candidate, Verified
from sortbot.perception.shot import DESCRIPTOR_LEN
from sortbot.perception.simviews import model_specs
from sortbot.perception.verify import Hypothesis, VerifyParams, unusual
from sortbot.workcell.objects import OBJECT_CLASSES, ObjectClass

Band = tuple[float, float]


def _bands(cls: ObjectClass) -> list[tuple[Band, bool]]:
    return class_bands(cls.sizes, cls.supported)


@pytest.mark.parametrize("name", sorted(c.name for c in OBJECT_CLASSES.values() if not c.container))
def test_loose_bands_cover_the_supported_sizes(name: str) -> None:
    cls = OBJECT_CLASSES[name]
    bands = _bands(cls)
    lo, hi = cls.supported
    assert bands[0][0][0] == pytest.approx(lo) and bands[-1][0][1] == pytest.approx(hi)
    for (a, _), (b, _) in itertools.pairwise(bands):
        assert b[0] <= MAX_GAP * a[1]  # no gap a model would have to stretch across
    assert all(b / a <= MAX_RATIO + 1e-9 for (a, b), _ in bands)
    assert sorted(b for b, own in bands if own) == sorted(cls.sizes.values())
    assert len(bands) > len(cls.sizes)  # every class is modelled beyond its own bands


def test_a_wide_gap_between_bands_gets_a_band() -> None:
    bands = [b for b, own in _bands(OBJECT_CLASSES["ball"]) if not own]
    assert (0.065, 0.095) in bands


def test_every_class_is_modelled_at_its_bands() -> None:
    for cls in OBJECT_CLASSES.values():
        specs = [(s.size_range, s.usual) for s in model_specs() if s.label == cls.name]
        bands = class_bands(cls.sizes, cls.supported, cls.container is not None)
        assert sorted(specs) == [((round(a, 4), round(b, 4)), own) for (a, b), own in bands]


@pytest.mark.parametrize("name", sorted(c.name for c in OBJECT_CLASSES.values() if c.container))
def test_containers_are_modelled_up_to_their_largest_supported_size_in_narrow_bands(
    name: str,
) -> None:
    """A container's walls keep their height whatever its size: a model scaled far from its
    own size has walls of the wrong height, so its bands above its own are as narrow as its
    own; none below (one seen in part is as large as a smaller one)."""
    cls = OBJECT_CLASSES[name]
    bands = class_bands(cls.sizes, cls.supported, container=True)
    own = min(b[0] for b in cls.sizes.values())
    assert bands[0][0][0] == pytest.approx(own) and bands[-1][0][1] == pytest.approx(
        cls.supported[1]
    )
    for (a, _), (b, _) in itertools.pairwise(bands):
        assert b[0] <= MAX_GAP * a[1]
    assert all(b / a <= CONTAINER_RATIO + 1e-9 for (a, b), _ in bands)
    assert sorted(b for b, own in bands if own) == sorted(cls.sizes.values())


def _model(
    label: str,
    lo: float,
    hi: float,
    usual: bool = True,
    bands: tuple[Band, ...] = (),
    whole: Band = (0.0, 0.0),
) -> ObjectModel:
    return ObjectModel(
        label,
        "sphere",
        (lo + hi) / 2,
        ("red",),
        np.zeros((1, 3)),
        np.ones((1, DESCRIPTOR_LEN), dtype=np.float32),
        np.zeros((1, 9), dtype=np.float32),
        np.zeros((1, 3)),
        size_range=(lo, hi),
        usual=usual,
        usual_bands=bands,
        class_range=whole,
    )


APPLE = [_model("apple", *b) for b in ((0.043, 0.06), (0.06, 0.068), (0.085, 0.095))]
TOMATO = [_model("tomato", 0.055, 0.062)]


def _ranked(size: float, models: Sequence[ObjectModel]) -> list[Candidate]:
    ext = Extent((0.0, 0.0, 0.0), size, size, size, size)
    return [Candidate(float(k), m, ext, 0.0, "red") for k, m in enumerate(models)]


def _sizes(out: Sequence[Candidate]) -> list[tuple[str, Band]]:
    return [(c.model.label, c.model.size_range) for c in out]


def test_a_whole_cluster_poses_the_two_bands_nearest_its_size() -> None:
    out = _bands_posed(_ranked(0.066, [*APPLE, *TOMATO]), lambda: False, VerifyParams())
    assert _sizes(out) == [
        ("apple", (0.043, 0.06)),
        ("apple", (0.06, 0.068)),
        ("tomato", (0.055, 0.062)),
    ]


def test_a_partly_seen_cluster_poses_no_band_below_its_size_in_view() -> None:
    # 0.07 in view: the object is at least that big, so neither 0.043-0.060 nor (beyond the
    # slack) 0.060-0.068 may be it, however well the smaller models fit the part in view
    out = _bands_posed(_ranked(0.07, APPLE), lambda: True, VerifyParams(lower_bound_slack=0.02))
    assert _sizes(out) == [("apple", (0.085, 0.095))]
    whole = _bands_posed(_ranked(0.07, APPLE), lambda: False, VerifyParams())
    assert ("apple", (0.06, 0.068)) in _sizes(whole)


def test_a_part_larger_than_every_band_poses_the_largest() -> None:
    out = _bands_posed(_ranked(0.2, APPLE), lambda: True, VerifyParams())
    assert _sizes(out) == [("apple", (0.085, 0.095))]


def _verified(model: ObjectModel, score: float, size: float, partial: bool = True) -> Verified:
    h = Hypothesis((0,), model, None, 1.0, 1.0, 0.001, size / model.size)
    ext = Extent((0.0, 0.0, 0.0), size, size, size, size)
    return Verified(score, h, ext, "red", unusual(h, size, VerifyParams(), partial))


CUBE = _model("cube", 0.04, 0.045, bands=((0.04, 0.06),))
BALL = _model("ball", 0.039, 0.055, usual=False, bands=((0.055, 0.065), (0.095, 0.105)))
SMALL_BALL = _model("ball", 0.055, 0.065, bands=BALL.usual_bands)


def test_a_size_its_class_seldom_comes_in_yields_to_another_class_at_a_usual_one() -> None:
    # a 4.4 cm cube in a basket: a 4 cm ball fits its visible part a little closer
    cube, ball = _verified(CUBE, 12.0, 0.044), _verified(BALL, 10.0, 0.040)
    assert _chosen([ball, cube]) is cube
    # ... but of one class the closer fit is kept, whatever its size
    small = _verified(SMALL_BALL, 11.0, 0.056)
    assert _chosen([small, ball]) is ball
    # ... unless the cluster is seen only in part: the view does not pin its size, and a usual
    # size that explains it as closely is believed (a banana half hidden behind a can)
    assert _chosen([small, ball], in_part=True) is small
    # ... and a size beyond the usual is believed when it explains the cluster far better
    assert _chosen([_verified(CUBE, 60.0, 0.044), ball]) is ball


def test_usual_models_are_shortlisted_against_the_nearest_usual_one() -> None:
    # the top of a pear the lemon before it hides: a 4.3 cm apple's descriptors are nearer
    apple = _model("apple", 0.043, 0.06, usual=False, whole=(0.043, 0.133))
    pear = _model("pear", 0.1, 0.11, whole=(0.057, 0.154))
    ranked = [Candidate(5.0, apple, EXT, 0.0, "yellow"), Candidate(7.8, pear, EXT, 0.0, "yellow")]
    ctx = cast(Context, SimpleNamespace(config=PerceptionConfig()))
    assert [c.model.label for c in _shortlist(ranked, ctx)] == ["apple", "pear"]
    usual = _model("apple", 0.06, 0.068, whole=(0.043, 0.133))
    wider = [Candidate(5.0, usual, EXT, 0.0, "yellow"), ranked[1]]
    assert [c.model.label for c in _shortlist(wider, ctx)] == ["apple"]


EXT = Extent((0.0, 0.0, 0.0), 0.06, 0.06, 0.06, 0.06)


CUP = _model("cup", 0.057, 0.08, usual=False, bands=((0.08, 0.105),))
SMALL_EGG = _model("egg", 0.036, 0.05, usual=False, bands=((0.05, 0.064),))
EGG = _model("egg", 0.05, 0.055, bands=SMALL_EGG.usual_bands)


def test_of_a_cluster_seen_whole_the_shape_outweighs_an_unusual_size() -> None:
    # beyond 1002: a 6 cm cup fits its cluster far closer than a 4.9 cm cube (scores 18.0
    # against 32.8), but cups usually come in 8-10.5 cm: 35 % off, more than the fit's margin
    cube = _verified(CUBE, 32.8, 0.049, partial=False)
    cup = _verified(CUP, 18.0, 0.059, partial=False)
    assert _chosen([cube, cup]) is cup
    # seen in part the shape says less: the size counts in full
    assert (
        _chosen([_verified(CUBE, 32.8, 0.049), _verified(CUP, 18.0, 0.059)]).hypothesis.model
        is CUBE
    )


def test_of_a_cluster_seen_whole_a_class_is_sized_by_the_model_whose_band_holds_the_fit() -> None:
    # beyond 1001: a 4.2 cm egg; the 5.2 cm model shrunk to 4.6 cm fits a little closer
    # (27.5 against 28.3) than the 4.3 cm one fitted at 4.5 cm, but beyond its own band
    small = _verified(SMALL_EGG, 28.3, 0.045, partial=False)
    usual = _verified(EGG, 27.5, 0.046, partial=False)
    assert _chosen([usual, small]) is small
    # within its own band the closer fit is kept
    assert _chosen([_verified(EGG, 27.5, 0.051, partial=False), small]).hypothesis.model is EGG


def test_of_a_cluster_seen_in_part_the_usual_bands_are_posed_first() -> None:
    # heldout9 fruit_stall: a brown box the image border cuts; its four bands above its own
    # came first in eq. 6's order and the three posed left its own 0.27 m band out
    own = _model("box", 0.26, 0.28)
    above = [_model("box", lo, hi, usual=False) for lo, hi in ((0.35, 0.38), (0.41, 0.45))]
    bigger = _model("box", 0.30, 0.32)
    short = [Candidate(6.0 + k, m, EXT, 0.0, "brown") for k, m in enumerate([*above, own, bigger])]
    posed = [c.model for c in _first_posed(short, lambda: True, 0.22)[:3]]
    assert posed == [own, bigger, above[0]]
    # seen whole, eq. 6's order stands
    assert [c.model for c in _first_posed(short, lambda: False, 0.22)] == [c.model for c in short]
    # and a loose class's band beyond its own keeps its place (a 9 cm bottle beside a glass)
    assert [c.model for c in _first_posed(short, lambda: True, 0.5)] == [c.model for c in short]


GAP_BALL = _model("ball", 0.065, 0.095, usual=False, bands=BALL.usual_bands)
USUAL_APPLE = _model("apple", 0.06, 0.068, bands=((0.06, 0.095),))


def test_of_a_cluster_seen_whole_a_size_between_its_class_usual_ones_is_not_unusual() -> None:
    # heldout19 toy_room: a 7 cm red ball, between the 6 and 10 cm balls usually seen, fits
    # closer than the 6.4 cm apple model scaled to it (18.1 against 21.2); with the gap
    # counted against it (7 %) it was named an apple, as were 7 and 9 cm red balls on 4 more
    # outside scenes
    ball = _verified(GAP_BALL, 18.1, 0.069, partial=False)
    apple = _verified(USUAL_APPLE, 21.2, 0.070, partial=False)
    assert ball.unusual == 0.0
    assert _chosen([apple, ball]) is ball
    # beyond the smallest and largest usual sizes the size still counts (capped)
    assert _verified(BALL, 18.1, 0.045, partial=False).unusual > 0.0
    # seen in part each usual band counts in full: an apple the border cuts is a ball too
    assert _verified(GAP_BALL, 18.1, 0.069).unusual > 5.0
    cut = [_verified(USUAL_APPLE, 21.2, 0.070), _verified(GAP_BALL, 18.1, 0.069)]
    assert _chosen(cut, in_part=True).hypothesis.model is USUAL_APPLE
