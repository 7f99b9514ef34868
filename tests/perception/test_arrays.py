"""numpy's unique, percentile and median, done without what imports numpy.ma (np.unique, the
NaN check of np.median): the same values and types, so replacing them changes no map."""

from __future__ import annotations

import numpy as np

from sortbot.perception.arrays import median_rows, percentile, unique


def test_unique_is_numpys() -> None:
    rng = np.random.default_rng(0)
    for t in range(300):
        n = int(rng.integers(0, 200))
        a = rng.integers(0, 40, n) if t % 2 else rng.random(n).round(2)
        got, want = unique(a), np.unique(a)
        assert got.dtype == want.dtype and np.array_equal(got, want)


def test_percentile_is_numpys_to_the_bit() -> None:
    rng = np.random.default_rng(1)
    for t in range(500):
        n = int(rng.integers(1, 3000))
        a = rng.normal(size=n) * 0.05
        if t % 3 == 0:
            a = np.round(a, 3)  # ties
        q = [99.0, 98.0, 2.0, 50.0, 100.0, 0.0, float(rng.uniform(0, 100))][t % 7]
        assert percentile(a, q) == float(np.percentile(a, q))


def test_median_rows_is_numpys_to_the_bit() -> None:
    rng = np.random.default_rng(2)
    for _ in range(100):
        n = int(rng.integers(1, 2000))
        colours = rng.integers(0, 256, (n, 3)).astype(np.uint8)  # a cluster's colours
        footprint = rng.normal(size=(n, 2))
        lab = rng.normal(size=(n, 3)).astype(np.float32)
        for got, want in (
            (median_rows(colours), np.median(colours, axis=0)),
            (median_rows(footprint), np.median(footprint, axis=0)),
            (median_rows(lab), np.median(lab, axis=0)),
        ):
            assert got.dtype == want.dtype and np.array_equal(got, want)
