"""seawater_addon.api: the surface a script floats things on is the surface that renders."""

import math

import bpy
import numpy as np
import pytest

from seawater_addon import api
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import ParameterError, SeaParams


def world_vertices(obj):
    local = sea_object.evaluated_positions(obj).astype(np.float64)
    m = np.array(obj.matrix_world, np.float64)
    return local @ m[:3, :3].T + m[:3, 3]


@pytest.mark.parametrize("choppiness", [0.0, 0.9])
def test_height_and_normal_at_equal_the_evaluated_mesh(scene, choppiness):
    # min_wavelength 8 m: ten vertices per shortest wave, so the mesh's triangles resolve its slopes
    params = SeaParams(
        extent="PATCH", waves=24, resolution=160, size=120.0, min_wavelength=8.0, choppiness=choppiness, seed=5
    )
    obj = sea_object.create_sea(scene.collection, params)
    obj.location = (30.0, -12.0, 1.5)  # a sea moved and turned: world points, not the sea's own
    obj.rotation_euler = (0.0, 0.0, math.radians(35.0))
    rng = np.random.default_rng(1)
    inner = np.arange(160 * 160).reshape(160, 160)[2:-2, 2:-2].ravel()  # off the border: one-sided normals
    for frame in (1, 37, 250):
        scene.frame_set(frame)
        v = world_vertices(obj)
        pick = rng.choice(inner, 300, replace=False)
        z = api.height_at(obj, v[pick, 0], v[pick, 1], frame)
        assert np.ptp(v[pick, 2]) > 0.3  # real waves
        assert np.max(np.abs(z - v[pick, 2])) < 1e-4, frame
        # the mesh's own vertex normals (averaged from its triangles) against the analytic normal
        ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
        me = ev.to_mesh()
        vn = np.empty(len(me.vertices) * 3, np.float32)
        me.vertex_normals.foreach_get("vector", vn)
        ev.to_mesh_clear()
        m3 = np.array(obj.matrix_world, np.float64)[:3, :3]
        mesh_n = vn.reshape(-1, 3)[pick] @ m3.T
        n = api.normal_at(obj, v[pick, 0], v[pick, 1], frame)
        angle = np.degrees(np.arccos(np.clip(np.sum(n * mesh_n, -1) / np.linalg.norm(mesh_n, axis=-1), -1, 1)))
        assert np.all(angle < 0.5), angle.max()
    with pytest.raises(ParameterError, match="sea: expected a sea object"):
        api.height_at(scene.camera if scene.camera else None, 0.0, 0.0, 1)
