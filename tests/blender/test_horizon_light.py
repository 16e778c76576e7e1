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
from seawater_addon.blender.look import far_shading, images, shading
from seawater_addon.blender.sea import camera_follow, sea_object
from seawater_addon.core import waves as W
from seawater_addon.core.params import SeaParams
from seawater_addon.core.scene_file import parse_scene
from seawater_addon.node_library import node_groups as ng

HEIGHT = 10.0  # the camera above the water: its horizon is 11.3 km away


def _read(me, name):
    out = np.empty(len(me.vertices), np.float32)
    me.attributes[name].data.foreach_get("value", out)
    return out


def _slopes(sea, at, far):
    """Over the vertices at horizontal distances 0.8-1.2 x each of ``at`` from the camera: the
    mean-square slope of the evaluated normals; of the shading normals, those tilted by the far
    waves the shader draws there (``far``: node_groups.far_waves.draw of the vertices' stored
    inputs); and the Beckmann roughness's share (the geometry's lost slope less what is drawn)."""
    scene = bpy.context.scene
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    ev = sea.evaluated_get(dg)
    me = ev.to_mesh()
    try:
        n = len(me.vertices)
        co = np.empty(n * 3, np.float32)
        me.vertices.foreach_get("co", co)
        lost = _read(me, ng.sea.ATTR_LOST_SLOPE)
        far_inputs = np.empty(n * 4, np.float32)
        me.attributes[ng.sea.ATTR_FAR].data.foreach_get("color", far_inputs)
        footprint, inverse_spacing = far_inputs.reshape(-1, 4)[:, :3], far_inputs.reshape(-1, 4)[:, 3]
        corner = np.empty(len(me.loops) * 3, np.float32)
        me.corner_normals.foreach_get("vector", corner)
        index = np.empty(len(me.loops), np.int32)
        me.loops.foreach_get("vertex_index", index)
        uv = np.empty(len(me.loops) * 2, np.float32)
        me.uv_layers[ng.sea.UV_MAP].data.foreach_get("uv", uv)
    finally:
        ev.to_mesh_clear()
    normal = np.zeros((n, 3))
    normal[index] = corner.reshape(-1, 3)  # the horizon sea's normals are per vertex
    rest = np.zeros((n, 2))
    rest[index] = (uv.reshape(-1, 2) - 0.5) * sea.seawater.size  # the rest position, as the shader reads it
    geometry = -normal[:, :2] / normal[:, 2:]  # (dH/dx, dH/dy) of the normal (-dH/dx, -dH/dy, 1)
    seconds = scene.frame_current / (scene.render.fps / scene.render.fps_base)
    pixels = {
        "X": rest[:, 0],
        "Y": rest[:, 1],
        "Time": np.full(n, far["time"](seconds)),
        "Inverse Spacing": inverse_spacing,
        "Stretch X": footprint[:, 0],
        "Stretch Y": footprint[:, 1],
        "Inverse Footprint Squared": footprint[:, 2],
    }
    gx, gy, added = ng.far_waves.draw(pixels, far["constants"])
    shading = (geometry[:, 0] + gx) ** 2 + (geometry[:, 1] + gy) ** 2
    xy = co.reshape(-1, 3)[:, :2] - np.array(scene.camera.location[:2])
    d = np.hypot(xy[:, 0], xy[:, 1])
    rings = [(d > 0.8 * r) & (d < 1.2 * r) for r in at]
    geo2 = (geometry**2).sum(axis=1)
    rough = np.maximum(lost - added, 0.0)
    return [(geo2[ring].mean(), shading[ring].mean(), rough[ring].mean(), lost[ring].mean()) for ring in rings]


def test_the_total_mean_square_slope_is_the_same_at_10_m_1_km_and_10_km(scene):
    """Shading normals + roughness (the rest of the shader's m^2 and the detail map are the same
    everywhere) against the wave table's whole sum of A^2 k^2 / 2, derived by hand. The shading
    normals are the evaluated geometry's, tilted by the far waves the shader draws at each vertex,
    in phase with the geometry's own share of each wave; the roughness gets what neither carries.
    Over 32 camera positions across 10 km (a ring 10 m wide holds few of the longer waves: one
    position scatters by 17%). Near, the geometry carries the waves; at 1 km the drawn normals
    add the waves square to the view; at 10 km, where the waves are under a pixel, the roughness."""
    cam = bpy.data.objects.new("Slope Camera", bpy.data.cameras.new("Slope Camera"))
    scene.collection.objects.link(cam)
    cam.rotation_euler = Euler((math.radians(88.0), 0.0, 0.0))
    cam.data.clip_end = 20000.0
    r = scene.render
    saved = scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage
    scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = cam, 1920, 1080, 100
    try:
        params = SeaParams(waves=16)
        sea = sea_object.create_sea(scene.collection, params)
        camera_follow.update_inputs(sea, scene)
        table = sea.data.attributes
        amp, kx, ky = (np.array([d.value for d in table[c].data], np.float64) for c in ("amplitude", "kx", "ky"))
        whole = float(np.sum(0.5 * amp**2 * (kx**2 + ky**2)))
        waves = W.make_waves_cached(sea_object.params_of(sea))
        pick = ng.far_waves.chosen(waves.amplitude, waves.kx, waves.ky)
        far = {
            "constants": ng.far_waves.trio_constants(
                *(getattr(waves, c)[pick] for c in ("amplitude", "kx", "ky", "omega", "phase"))
            ),
            "time": lambda seconds: W.sim_time(params, seconds),
        }
        at = (10.0, 1000.0, 10000.0)
        rng = np.random.default_rng(3)
        seen = []
        for i in range(32):
            cam.location = (*rng.uniform(-5000.0, 5000.0, 2), HEIGHT)
            scene.frame_set(1 + 13 * i)
            seen.append(_slopes(sea, at, far))
    finally:
        scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = saved
    geometry, shading, rough, lost = np.array(seen).mean(axis=0).T
    total = (shading + rough) / whole
    said = f"geometry {geometry}, shading normals {shading}, roughness {rough}, lost {lost}, whole {whole}"
    assert lost[0] < 0.05 * whole and geometry[2] < 0.05 * whole, said  # near, the geometry; far, not
    # At 1 km the view is 0.6 degrees above the sea: only waves running across it are 8 pixels
    # long on screen, and the normals draw those (measured: 1.7x the geometry's share).
    assert shading[1] > 1.5 * geometry[1] and rough[2] > 0.9 * whole, said
    np.testing.assert_allclose(total, 1.0, atol=0.1, err_msg=said)
    np.testing.assert_allclose((geometry + lost) / whole, 1.0, atol=0.1, err_msg=said)  # without them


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


ONE_WAVE_SCENE = {
    "camera": {"location": [0.0, 0.0, 300.0], "look_at": [0.0, 300.0, 0.0], "lens": 35.0, "clip_end": 20000.0},
    "sea": {"extent": "HORIZON", "waves": 1, "time_scale": 0.0, "choppiness": 0.0, "seed": 3},
    "shading": {"normal_map": False},
    "render": {"engine": "CYCLES", "resolution": [96, 54], "samples": 1},
}


def _normal_slopes(scene, tmp_path, tag):
    """(dH/dx, dH/dy) of the shading normal at every pixel: the surface's N debug channel, one
    ray through each pixel's centre."""
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.cycles.filter_width = 0.01
    scene.view_settings.view_transform = "Standard"
    path = Path(tmp_path) / f"{tag}.exr"
    renderer.render_still(scene, path)
    n = images.read_image(path)[..., :3].astype(np.float64) * 2.0 - 1.0
    return -n[..., :2] / n[..., 2:]


def _sea_points(scene):
    """Where each pixel's centre ray meets the sea's plane z = 0, rows from the top."""
    cam = scene.camera
    w, h = scene.render.resolution_x, scene.render.resolution_y
    half = cam.data.sensor_width / 2.0 / cam.data.lens  # the sensor fits the wider side
    u = ((np.arange(w) + 0.5) / w - 0.5) * 2.0 * half
    v = (0.5 - (np.arange(h) + 0.5) / h) * 2.0 * half * h / w
    rays = np.stack(np.broadcast_arrays(u[None, :], v[:, None], -1.0), axis=-1)
    pose = cam.matrix_basis  # no parent; matrix_world waits for a depsgraph of this scene
    rays = rays @ np.array(pose.to_3x3()).T
    origin = np.array(pose.translation)
    t = -origin[2] / rays[..., 2]
    return origin[0] + t * rays[..., 0], origin[1] + t * rays[..., 1]


@pytest.mark.render
def test_the_normals_draw_the_wave_the_geometry_lets_go(tmp_path):
    """One wave, seen from 300 m: the geometry is too coarse for it (128 m spacing at this
    size), its pixels are ~15 to the wavelength. The shading normals carry its slope, along its
    direction only, with its mean square A^2 k^2 / 2 (derived by hand); without the far waves
    the normals are flat. A render of the material as built: the nodes, their wiring, the
    sea's stored inputs and the rest position read from the UVs."""
    before = bpy.context.scene
    scene = scene_build.build_scene(parse_scene(ONE_WAVE_SCENE, "one_wave.toml"))
    try:
        sea = next(o for o in scene.objects if sea_object.is_sea(o))
        table = sea.data.attributes
        amp, kx, ky = (table[c].data[0].value for c in ("amplitude", "kx", "ky"))
        k = math.hypot(kx, ky)
        assert 2.0 * math.pi / k < 2.0 * 128.0  # the geometry carries none of it
        material = sea.active_material
        shading.set_debug(material, "N")
        s = _normal_slopes(scene, tmp_path, "far")
        along = (s[..., 0] * kx + s[..., 1] * ky) / k
        across = (s[..., 1] * kx - s[..., 0] * ky) / k
        want = 0.5 * amp * amp * k * k
        assert np.mean(along**2) == pytest.approx(want, rel=0.2)
        assert np.mean(across**2) < 0.02 * want
        # In phase: the slope of the wave at the point each pixel's centre ray meets the (flat)
        # sea, -k A sin(theta) along the wave, from the camera's own rays.
        x, y = _sea_points(scene)
        phase = table["phase"].data[0].value
        expected = -k * amp * np.sin(kx * x + ky * y + phase)  # time scale 0: t = 0
        assert np.sqrt(np.mean((along - expected) ** 2)) < 0.15 * math.sqrt(want)
        nodes = material.node_tree.nodes
        far_shading.remove(material, nodes[shading.GROUP_NODE], nodes[shading.LOST_SLOPE].outputs["Fac"])
        flat = _normal_slopes(scene, tmp_path, "flat")
        assert np.mean((flat**2).sum(axis=-1)) < 0.02 * want
    finally:
        bpy.data.scenes.remove(scene)
    assert bpy.context.scene == before


def _trios(material):
    return sum(1 for n in material.node_tree.nodes if n.name.startswith(far_shading.TRIO.format("")))


def test_a_horizon_sea_s_material_draws_its_far_waves_and_a_patch_s_does_not(scene):
    """One trio node per three waves on a horizon sea, rebuilt as its settings change; none on a
    patch, whose geometry carries every wave, nor with the shading's far_waves off."""
    params = SeaParams(waves=16)
    material = shading.sea_material(params, scene=scene)
    sea = sea_object.create_sea(scene.collection, params, material=material)
    group = shading.surface_node(material)

    def source():
        return group.inputs["Slope Variance"].links[0].from_node

    assert _trios(material) == 6 and group.inputs["Far Slope"].is_linked
    assert source().parent is not None and source().parent.name == far_shading.FRAME
    sea.seawater.extent = "PATCH"
    assert _trios(material) == 0 and not group.inputs["Far Slope"].is_linked
    assert source().name == shading.LOST_SLOPE
    sea.seawater.extent = "HORIZON"
    sea.seawater.waves = 40
    assert _trios(material) == ng.far_waves.TRIOS_MAX  # 40 waves: the 33 steepest
    # The drawn waves keep the geometry's clock (core.waves.sim_time): time scale and offset.
    sea.seawater.time_scale, sea.seawater.time_offset = 0.5, 3.0
    scene.frame_set(48)
    clock = material.node_tree.nodes[far_shading.FRAME + " Time"].outputs["Value"].default_value
    seconds = 48 / (scene.render.fps / scene.render.fps_base)
    assert clock == pytest.approx(W.sim_time(sea_object.params_of(sea), seconds), rel=1e-6)
    plain = shading.sea_material(params, shading={"far_waves": False}, scene=scene)
    assert _trios(plain) == 0 and shading.surface_node(plain).inputs["Slope Variance"].links[0].from_node.name == (
        shading.LOST_SLOPE
    )
    bpy.data.materials.remove(plain)
