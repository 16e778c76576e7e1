"""Our floor caustics against Cycles' own (Manifold Next Event Estimation) on one small scene:
the same sea mesh, floor and sun. The numbers measured are in docs/benchmarks.md."""

import pytest

from benchmarks import caustics_cycles


def test_our_caustics_match_cycles_mnee():
    r, _cycles, _ours = caustics_cycles.compare(pixels=32, samples=128)
    assert r["contrast_ours"] > 0.2  # a real caustic pattern, not a flat floor
    assert r["mean_ratio"] == pytest.approx(1.0, abs=0.02)  # the same flux reaches the floor
    assert r["corr_1"] > 0.98  # the same bright lines in the same places
    # MNEE clamps its geometry term (at 2), so its brightest lines are a little dimmer
    assert r["contrast_cycles"] == pytest.approx(r["contrast_ours"], rel=0.15)
