"""The bake's size bound and the horizon bake's camera path, by hand."""

import numpy as np

from seawater_addon.core import bake_plan
from seawater_addon.core.params import SeaParams

IDENTITY = np.eye(4)


def test_a_patch_bake_counts_its_grid():
    assert bake_plan.sea_vertices(SeaParams(extent="PATCH", resolution=300), 1e-3) == 90_000
    # 100 vertices, 3 frames: 96 bytes once, 24 per frame each (position and three floats).
    assert bake_plan.bake_bytes(100, 3) == 100 * (96 + 3 * 24)
    # A horizon sea's mesh is new every frame: its topology, normals, UVs come with each one.
    assert bake_plan.bake_bytes(100, 3, horizon=True) == 100 * 3 * (96 + 24 + 12 + 8 + 32)


def test_a_horizon_bake_counts_more_levels_than_any_one_camera_height_needs():
    p = SeaParams(extent="HORIZON")
    angle = 2.0 * 18.0 / 50.0 / 1920.0
    n = 2.0 / (p.detail * angle)  # the ring's half-width in cells, before rounding to even
    one_level = (2 * round(n / 2) + 1) ** 2
    bound = bake_plan.sea_vertices(p, angle)
    assert bound > 5 * one_level  # several levels...
    assert bound < 20 * one_level  # ...but not more than the ~11 a camera can need


def test_the_camera_path_tells_a_moved_camera_from_a_still_one():
    moved = IDENTITY.copy()
    moved[0, 3] = 1e-3  # a millimetre along x
    path = bake_plan.camera_path_key([(IDENTITY, 4e-4), (IDENTITY, 4e-4)])
    assert len(path) == 2 * 17
    assert not bake_plan.camera_moved(path, 10, 11, IDENTITY, 4e-4)
    assert not bake_plan.camera_moved(path, 10, 11, IDENTITY + 1e-5, 4e-4)  # within tolerance
    assert bake_plan.camera_moved(path, 10, 11, moved, 4e-4)
    assert bake_plan.camera_moved(path, 10, 10, IDENTITY, 4.01e-4)  # another lens: the levels resize
    assert not bake_plan.camera_moved(path, 10, 12, moved, 4e-4)  # not a baked frame: not judged
    assert not bake_plan.camera_moved(path, 10, 9, moved, 4e-4)
