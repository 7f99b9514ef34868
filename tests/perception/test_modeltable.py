"""The colour and size tests of every model at once (``modeltable``) against the per-model
functions they stand for (``verify.color_match``, ``verify.size_outside``), to the bit: the
candidates a cluster gets, and their eq. 6 order, must not change."""

from __future__ import annotations

import numpy as np

from sortbot.perception.models import load_models
from sortbot.perception.modeltable import model_table
from sortbot.perception.verify import color_match, lab, size_outside


def test_every_models_colour_and_size_tests_at_once_are_each_models() -> None:
    models = load_models()
    table = model_table(models)
    assert model_table(models) is table  # made once per database
    rng = np.random.default_rng(3)
    names = [*sorted({c for m in models for c in m.colors}), "purple"]
    colours = rng.integers(0, 256, (60, 3)).astype(np.uint8)
    colours[:5] = [[255, 255, 255], [0, 0, 0], [200, 30, 35], [128, 128, 128], [250, 250, 240]]
    for k, rgb in enumerate(colours):
        cl, ca, cb = lab(rgb).reshape(-1)[:3].tolist()
        name = names[k % len(names)]
        de, which = table.color_matches((cl, ca, cb), name)
        for i, m in enumerate(models):
            want, want_name = color_match(m, rgb, name, (cl, ca, cb))
            assert de[i] == want or (np.isinf(de[i]) and np.isinf(want)), (m.label, rgb)
            if m.rgb:
                assert m.colors[int(which[i])] == want_name
    sizes = np.concatenate([rng.uniform(0.01, 0.5, 200), [m.class_sizes[0] for m in models]])
    for size in sizes:
        each = np.full(len(models), size) * table.scale
        for partial in (False, True):
            got = table.size_outside(each, partial)
            outside = [
                size_outside(m, float(s), partial) for m, s in zip(models, each, strict=True)
            ]
            assert got.tolist() == outside
