"""The same light at every distance (#14 item 4): waves the horizon sea's geometry fades out hand
their slopes to the shader, so the sea's total mean-square slope is the same near and far, and
the far sea does not shimmer while the camera moves (that it is no mirror either, the glitter's
width on a horizon sea says: tests/blender/test_glitter.py)."""

import math
from pathlib import Path

import bpy
import numpy as np
import pytest
from mathutils import Euler

from seawater_addon.blender import compat
from seawater_addon.blender.batch import renderer, scene_build
from seawater_addon.blender.look import images
from seawater_addon.blender.sea import camera_follow, sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.core.scene_file import parse_scene
from seawater_addon.node_library import node_groups as ng

HEIGHT = 10.0  # the camera above the water: its horizon is 11.3 km away


def _slopes(sea, at):
    """(mean-square slope of the evaluated normals, mean "slope lost") over the vertices at
    horizontal distances 0.8-1.2 x each of ``at`` from the camera."""
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    ev = sea.evaluated_get(dg)
    me = ev.to_mesh()
    try:
        n = len(me.vertices)
        co = np.empty(n * 3, np.float32)
        me.vertices.foreach_get("co", co)
        lost = np.empty(n, np.float32)
        me.attributes[ng.sea.ATTR_LOST_SLOPE].data.foreach_get("value", lost)
        corner = np.empty(len(me.loops) * 3, np.float32)
        me.corner_normals.foreach_get("vector", corner)
        index = np.empty(len(me.loops), np.int32)
        me.loops.foreach_get("vertex_index", index)
    finally:
        ev.to_mesh_clear()
    normal = np.zeros((n, 3))
    normal[index] = corner.reshape(-1, 3)  # the horizon sea's normals are per vertex
    slope2 = (normal[:, 0] ** 2 + normal[:, 1] ** 2) / normal[:, 2] ** 2
    xy = co.reshape(-1, 3)[:, :2] - np.array(bpy.context.scene.camera.location[:2])
    d = np.hypot(xy[:, 0], xy[:, 1])
    rings = [(d > 0.8 * r) & (d < 1.2 * r) for r in at]
    return [(slope2[ring].mean(), lost[ring].mean()) for ring in rings]


def test_the_total_mean_square_slope_is_the_same_at_10_m_1_km_and_10_km(scene):
    """Geometry + handed-on slope (the rest of the shader's m^2 and the detail map are the same
    everywhere) against the wave table's whole sum of A^2 k^2 / 2, derived by hand. The geometry's
    share is measured from its evaluated normals, over 32 camera positions across 10 km (a ring
    10 m wide holds few of the longer waves: one position scatters by 17%)."""
    cam = bpy.data.objects.new("Slope Camera", bpy.data.cameras.new("Slope Camera"))
    scene.collection.objects.link(cam)
    cam.rotation_euler = Euler((math.radians(88.0), 0.0, 0.0))
    cam.data.clip_end = 20000.0
    r = scene.render
    saved = scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage
    scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = cam, 1920, 1080, 100
    try:
        sea = sea_object.create_sea(scene.collection, SeaParams(waves=16))
        camera_follow.update_inputs(sea, scene)
        table = sea.data.attributes
        amp, kx, ky = (np.array([d.value for d in table[c].data], np.float64) for c in ("amplitude", "kx", "ky"))
        whole = float(np.sum(0.5 * amp**2 * (kx**2 + ky**2)))
        at = (10.0, 1000.0, 10000.0)
        rng = np.random.default_rng(3)
        seen = []
        for i in range(32):
            cam.location = (*rng.uniform(-5000.0, 5000.0, 2), HEIGHT)
            scene.frame_set(1 + 13 * i)
            seen.append(_slopes(sea, at))
    finally:
        scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = saved
    geometry, lost = np.array(seen).mean(axis=0).T
    total = (geometry + lost) / whole
    assert lost[0] < 0.05 * whole and geometry[2] < 0.05 * whole  # near, the geometry; far, the shader
    np.testing.assert_allclose(total, 1.0, atol=0.1, err_msg=f"geometry {geometry}, lost {lost}, whole {whole}")


SHIMMER_SCENE = {
    "camera": {"location": [0.0, 0.0, HEIGHT], "look_at": [0.0, 100.0, 3.0], "lens": 35.0, "clip_end": 20000.0},
    "sun": {"elevation": 25.0, "azimuth": 250.0},  # behind the camera: no saturated glitter
    "sea": {"extent": "HORIZON", "waves": 16, "time_scale": 0.0, "choppiness": 0.8, "seed": 7},
    "render": {"engine": "CYCLES", "resolution": [192, 108], "samples": 16},
}


def _far_change(scene, tmp_path, tag):
    """Per-pixel change of the sea beyond 200 m (and short of the horizon) while the camera
    moves 2 m forward, the waves frozen: two Cycles renders with the same seed."""
    cam = scene.camera
    shots = []
    for i, y in enumerate((0.0, 2.0)):
        cam.location.y = y
        camera_follow.follow(scene, None)
        path = Path(tmp_path) / f"{tag}_{i}.png"
        renderer.render_still(scene, path)
        shots.append(images.read_image(path)[..., :3])
    w, h = SHIMMER_SCENE["render"]["resolution"]
    half_fov = math.atan(36.0 * h / w / 2.0 / 35.0)
    pitch = math.atan(7.0 / 100.0)

    def row(depression):  # the image row of a ray that far below the horizontal
        return h / 2 + math.tan(depression - pitch) / math.tan(half_fov) * h / 2

    far = np.abs(shots[1] - shots[0]).mean(-1)[int(row(0.0)) + 2 : int(row(math.atan(HEIGHT / 200.0))) + 1]
    assert far.shape[0] >= 8
    return float(far.mean()), float(np.percentile(far, 95))


@pytest.mark.render
def test_the_far_sea_does_not_shimmer_while_the_camera_moves(tmp_path):
    before = bpy.context.scene
    scene = scene_build.build_scene(parse_scene(SHIMMER_SCENE, "shimmer.toml"))
    try:
        _shimmer(scene, tmp_path)
    finally:
        bpy.data.scenes.remove(scene)  # a still renders without the scene being current
    assert bpy.context.scene == before


def _shimmer(scene, tmp_path):
    mean, p95 = _far_change(scene, tmp_path, "sea")
    # Measured 3e-6 mean, 0 at the 95th percentile: the far sea's waves are in its roughness.
    assert mean < 0.002 and p95 < 0.01, (mean, p95)
    # The control: the detail map at full strength out to the horizon (nothing handed on to the
    # roughness) shimmers: measured 0.015 mean, 0.035 at the 95th percentile.
    sea = next(o for o in scene.objects if sea_object.is_sea(o))
    mod = sea_object.sea_modifier(sea)
    for name, value in (("Map Shortest", 1e5), ("Map Longest", 2e5)):
        compat.set_modifier_input(mod, ng.groups.socket_identifier(mod.node_group, name), value)
    sea.update_tag()
    mean, p95 = _far_change(scene, tmp_path, "control")
    assert mean > 0.005 and p95 > 0.02, (mean, p95)
