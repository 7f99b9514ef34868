"""The size bands each class is modelled at, and which of a class's models a cluster poses."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from sortbot.perception.bands import MAX_GAP, MAX_RATIO, class_bands
from sortbot.perception.geometry import Extent
from sortbot.perception.models import ObjectModel
from sortbot.perception.recognise import _bands_posed
from sortbot.perception.records import Candidate
from sortbot.perception.shot import DESCRIPTOR_LEN
from sortbot.perception.verify import VerifyParams
from sortbot.workcell.objects import OBJECT_CLASSES


def _bands(cls):
    containers = [
        (c.colors, c.sizes.values())
        for c in OBJECT_CLASSES.values()
        if c is not cls and c.container is not None
    ]
    return class_bands(cls.sizes, cls.supported, cls.colors, containers if cls.container else [])


@pytest.mark.parametrize("name", sorted(c.name for c in OBJECT_CLASSES.values() if not c.container))
def test_loose_bands_cover_the_supported_sizes(name):
    cls = OBJECT_CLASSES[name]
    bands = _bands(cls)
    lo, hi = cls.supported
    assert bands[0][0][0] == pytest.approx(lo) and bands[-1][0][1] == pytest.approx(hi)
    for (a, _), (b, _) in itertools.pairwise(bands):
        assert b[0] <= MAX_GAP * a[1]  # no gap a model would have to stretch across
    assert all(b / a <= MAX_RATIO + 1e-9 for (a, b), _ in bands)
    assert sorted(b for b, own in bands if own) == sorted(cls.sizes.values())
    assert len(bands) > len(cls.sizes)  # every class is modelled beyond its own bands


def test_a_wide_gap_between_bands_gets_a_band():
    bands = [b for b, own in _bands(OBJECT_CLASSES["ball"]) if not own]
    assert (0.065, 0.095) in bands


def test_container_bands_keep_out_of_a_same_coloured_containers_bands():
    containers = [c for c in OBJECT_CLASSES.values() if c.container]
    for cls in containers:
        extra = [b for b, own in _bands(cls) if not own]
        assert extra, cls.name
        for other in containers:
            if other is cls or not set(cls.colors) & set(other.colors):
                continue
            for a, b in extra:
                for lo, hi in other.sizes.values():
                    assert b <= lo + 1e-9 or a >= hi - 1e-9, (cls.name, other.name, (a, b))


def _model(label, lo, hi):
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
    )


APPLE = [_model("apple", *b) for b in ((0.043, 0.06), (0.06, 0.068), (0.085, 0.095))]
TOMATO = [_model("tomato", 0.055, 0.062)]


def _ranked(size, models):
    ext = Extent((0.0, 0.0, 0.0), size, size, size, size)
    return [Candidate(float(k), m, ext, 0.0, "red") for k, m in enumerate(models)]


def _sizes(out):
    return [(c.model.label, c.model.size_range) for c in out]


def test_a_whole_cluster_poses_the_two_bands_nearest_its_size():
    out = _bands_posed(_ranked(0.066, [*APPLE, *TOMATO]), lambda: False, VerifyParams())
    assert _sizes(out) == [
        ("apple", (0.043, 0.06)),
        ("apple", (0.06, 0.068)),
        ("tomato", (0.055, 0.062)),
    ]


def test_a_partly_seen_cluster_poses_no_band_below_its_size_in_view():
    # 0.07 in view: the object is at least that big, so neither 0.043-0.060 nor (beyond the
    # slack) 0.060-0.068 may be it, however well the smaller models fit the part in view
    out = _bands_posed(_ranked(0.07, APPLE), lambda: True, VerifyParams(lower_bound_slack=0.02))
    assert _sizes(out) == [("apple", (0.085, 0.095))]
    whole = _bands_posed(_ranked(0.07, APPLE), lambda: False, VerifyParams())
    assert ("apple", (0.06, 0.068)) in _sizes(whole)


def test_a_part_larger_than_every_band_poses_the_largest():
    out = _bands_posed(_ranked(0.2, APPLE), lambda: True, VerifyParams())
    assert _sizes(out) == [("apple", (0.085, 0.095))]
