"""The cached model database is the database: the same arrays, the same derived data, the
same map; an edited database is loaded afresh."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from sortbot.perception import kernels, models
from sortbot.perception.models import default_models_dir, load_models
from sortbot.perception.pipeline import perceive
from sortbot.perception.warmup import synthetic_frame


@pytest.fixture
def cache_in(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    folder = tmp_path / "cache"
    monkeypatch.setattr(kernels, "kernel_folder", lambda: folder)
    return folder


def test_cached_models_are_the_models_and_give_the_same_map(cache_in: Path) -> None:
    fresh = load_models()  # from the files; writes the cache
    assert len(list(cache_in.glob("models-*"))) == 1
    cached = load_models()
    for a, b in zip(fresh, cached, strict=True):
        assert a.name == b.name
        for attr in ("keypoints", "frames", "cloud"):
            assert np.array_equal(getattr(a, attr), getattr(b, attr))
        assert np.array_equal(a.descriptors32, b.descriptors32)
        assert np.array_equal(a.stats().centroid, b.stats().centroid)
        assert np.array_equal(a.stats().std, b.stats().std)
        assert a.stats().count == b.stats().count
        assert a.grid.cell == b.grid.cell
        for attr in ("origin", "dims", "order", "starts", "gaps"):
            assert np.array_equal(getattr(a.grid, attr), getattr(b.grid, attr))
        assert np.array_equal(a.norms2, b.norms2) and np.array_equal(a.support, b.support)
        assert np.array_equal(a.supported, b.supported)
    frame = synthetic_frame()
    assert perceive(frame, fresh).map == perceive(frame, cached).map


def test_an_edited_database_is_loaded_afresh(cache_in: Path, tmp_path: Path) -> None:
    db = tmp_path / "models"
    shutil.copytree(default_models_dir(), db)
    first = load_models(db)
    (db / first[0].stem).with_suffix(".npz").touch()  # as a rebuild would
    shutil.copy(db / f"{first[1].stem}.npz", db / f"{first[0].stem}.npz")
    again = load_models(db)
    assert np.array_equal(again[0].cloud, first[1].cloud)
    assert len(list(cache_in.glob("models-*"))) == 1  # the old cache went


def test_a_small_database_is_not_cached(cache_in: Path, tmp_path: Path) -> None:
    db = tmp_path / "small"
    db.mkdir()
    shutil.copy(default_models_dir() / models.INDEX, db / models.INDEX)
    assert models._cache_folder(db) is None
