"""Fusing frames of a still scene, and what the image border cuts."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from sortbot.perception.errors import PerceptionError
from sortbot.perception.fusion import fuse
from sortbot.perception.warmup import synthetic_frame


def _noisy(n: int, sigma: float = 0.003):  # type: ignore[no-untyped-def]
    base = synthetic_frame()
    rng = np.random.default_rng(1)
    out = []
    for _ in range(n):
        noise = rng.normal(0.0, sigma, base.depth.shape) * (base.depth > 0)
        out.append(replace(base, depth=(base.depth + noise).astype(np.float32)))
    return base, out


@pytest.mark.parametrize("n", [3, 4, 5])
def test_fused_depth_is_the_per_pixel_median(n: int) -> None:
    base, frames = _noisy(n)
    fused = fuse(frames)
    valid = base.depth > 0
    expect = np.median(np.stack([f.depth for f in frames]), axis=0)
    assert np.allclose(fused.depth[valid], expect[valid], atol=1e-6)
    assert (fused.depth[~valid] == 0).all()
    single = np.abs(frames[0].depth[valid] - base.depth[valid]).std()
    assert np.abs(fused.depth[valid] - base.depth[valid]).std() < 0.8 * single


def test_a_pixel_valid_in_fewer_than_half_the_frames_stays_invalid() -> None:
    _, frames = _noisy(3)
    holes = [f.depth.copy() for f in frames]
    holes[0][100, 100] = holes[1][100, 100] = 0.0  # two of three lost it
    holes[2][200, 200] = 0.0  # one of three lost it: the other two decide
    fused = fuse([replace(f, depth=d) for f, d in zip(frames, holes, strict=True)])
    assert fused.depth[100, 100] == 0.0
    assert fused.depth[200, 200] == pytest.approx(
        0.5 * (holes[0][200, 200] + holes[1][200, 200]), abs=1e-6
    )


def test_frames_of_different_cameras_are_refused() -> None:
    _, frames = _noisy(2)
    K = frames[1].K.copy()
    K[0, 0] *= 1.1
    other = replace(frames[1], K=K)
    with pytest.raises(PerceptionError, match="one camera"):
        fuse([frames[0], other])
    with pytest.raises(PerceptionError, match="no frames"):
        fuse([])


def test_an_object_the_border_cuts_is_reported_not_dropped() -> None:
    from sortbot.perception.models import load_models
    from sortbot.perception.pipeline import UNIDENTIFIED, perceive, perceive_frames

    models = load_models()
    # the image's lower border crosses the table at x ~ 0.896: half the cube is out of view
    frame = synthetic_frame(cube=(0.89, -0.1))
    seen = perceive(frame, models).map
    cut = [o for o in seen if o.extra.get(UNIDENTIFIED) == "true"]
    assert len(cut) == 1 and cut[0].name == "object" and cut[0].shape == "unknown"
    assert abs(cut[0].x - 0.89) < 0.05 and abs(cut[0].y + 0.1) < 0.03
    assert [o.name for o in seen if o not in cut] == ["tomato"] or [
        o.shape for o in seen if o not in cut
    ] == ["sphere"]
    # the same cube in full view is no known model: nothing at all is reported for it
    whole = perceive(synthetic_frame(), models).map
    assert not any(o.extra.get(UNIDENTIFIED) for o in whole)
    fused = perceive_frames([frame, synthetic_frame(cube=(0.89, -0.1), seed=1)], models)
    assert "fuse" in fused.timings and len(fused.map) == len(seen)
