"""The object registry and the generated meshes."""

from __future__ import annotations

import numpy as np
import pytest

from sortbot.sim.footprint import Footprint, gap
from sortbot.workcell import OBJECT_CLASSES, WorkcellError, color_word, object_class


@pytest.mark.parametrize("name", sorted(OBJECT_CLASSES))
def test_every_class_builds_to_its_size_centred(name: str) -> None:
    cls = OBJECT_CLASSES[name]
    for lo, hi in cls.sizes.values():
        size = (lo + hi) / 2
        geometry = cls.geometry(size)
        assert max(geometry.extents) == pytest.approx(size, abs=1e-6)
        assert geometry.mass > 0
        if geometry.mesh is not None:
            v = geometry.mesh.vertices
            assert np.allclose((v.max(axis=0) + v.min(axis=0)) / 2, 0.0, atol=1e-9)
        for color in cls.colors:
            assert all(0.0 <= c <= 1.0 for c in cls.rgba(color))


def test_at_least_three_fruit_classes_and_a_distractor() -> None:
    fruit = {n for n, c in OBJECT_CLASSES.items() if c.is_fruit}
    assert {"apple", "banana", "lemon", "orange", "pear"} <= fruit
    assert {"red", "green"} <= set(OBJECT_CLASSES["apple"].colors)
    assert any(not c.is_fruit and c.container is None for c in OBJECT_CLASSES.values())
    assert OBJECT_CLASSES["basket"].container is not None


def test_unknown_class_and_colour_are_clear_errors() -> None:
    with pytest.raises(WorkcellError, match=r"unknown object class 'kiwi'.*apple"):
        object_class("kiwi")
    with pytest.raises(WorkcellError, match=r"no 'purple' apple.*green, red"):
        object_class("apple").rgba("purple")
    with pytest.raises(WorkcellError, match="size"):
        object_class("apple").geometry(5.0)


def test_chinese_words_map_to_the_same_classes() -> None:
    assert object_class("苹果") is object_class("apple")
    assert color_word("红色") == "red"


def test_footprint_gaps() -> None:
    box = Footprint(0.0, 0.0, (0.1, 0.05))
    assert gap(box, Footprint(0.25, 0.0, (0.05, 0.05))) == pytest.approx(0.1)
    turned = Footprint(0.0, 0.0, (0.1, 0.05), yaw=np.pi / 2)
    assert gap(turned, Footprint(0.0, 0.2, (0.05, 0.05), round=True)) == pytest.approx(0.05)
    assert gap(box, Footprint(0.05, 0.0, (0.02, 0.02), round=True)) < 0
