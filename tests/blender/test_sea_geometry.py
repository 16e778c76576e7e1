"""The Geometry Nodes sea against the numpy reference: metres, read from the depsgraph."""

import bpy
import numpy as np
import pytest

from seawater_addon.blender.sea import sea_object
from seawater_addon.core import waves as W
from seawater_addon.core.params import ParameterError, SeaParams
from seawater_addon.node_library import node_groups


def reference(params, frame, fps=24):
    """Displaced positions and fields from numpy, in Blender's grid vertex order."""
    ws = W.as_stored(W.make_waves(params))
    xs = W.grid_coordinates(params.size, params.resolution)
    f = W.evaluate_grid(ws, xs, xs, W.sim_time(params, frame / fps), params.choppiness)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    pos = np.stack([X + f["dx"], Y + f["dy"], f["height"]], -1).reshape(-1, 3)
    return pos, f


def add(scene, **kw):
    return sea_object.create_sea(scene.collection, SeaParams(**{"extent": "PATCH", **kw}))


@pytest.mark.parametrize(
    "waves, resolution, choppiness", [(1, 64, 0.7), (8, 256, 0.7), (64, 1024, 0.7), (16, 256, 0.0)]
)
def test_evaluated_positions_match_numpy(scene, waves, resolution, choppiness):
    """Choppiness 0 takes the group's pure-height branch (H only), choppy seas the full sum."""
    params = SeaParams(
        extent="PATCH", waves=waves, resolution=resolution, size=200.0, choppiness=choppiness, seed=waves
    )
    obj = sea_object.create_sea(scene.collection, params)
    scene.frame_set(37)
    got = sea_object.evaluated_positions(obj)
    want, f = reference(params, 37)
    assert got.shape == want.shape
    assert np.max(np.abs(f["height"])) > 0.05  # a real sea, not a flat plane
    assert np.max(np.abs(got - want)) < 1e-4


def test_the_sea_moves_with_the_timeline(scene):
    obj = add(scene, waves=16, resolution=32)
    scene.frame_set(1)
    a = sea_object.evaluated_positions(obj)
    scene.frame_set(49)
    b = sea_object.evaluated_positions(obj)
    assert np.max(np.abs(a[:, 2] - b[:, 2])) > 0.1
    assert np.max(np.abs(b - reference(sea_object.params_of(obj), 49)[0])) < 1e-4


def test_looping_sea_repeats_after_its_period(scene):
    obj = add(scene, waves=16, resolution=32, loop_period=10.0)
    scene.frame_set(5)
    a = sea_object.evaluated_positions(obj)
    scene.frame_set(5 + 240)  # 10 s at 24 fps
    b = sea_object.evaluated_positions(obj)
    assert np.max(np.abs(a - b)) < 1e-4


def test_tiled_sea_matches_at_opposite_edges(scene):
    obj = add(scene, waves=32, resolution=65, size=100.0, max_wavelength=100.0, tile=True)
    scene.frame_set(13)
    z = sea_object.evaluated_positions(obj)[:, 2].reshape(65, 65)
    assert np.max(np.abs(z[0] - z[-1])) < 1e-4 and np.max(np.abs(z[:, 0] - z[:, -1])) < 1e-4
    assert np.std(z) > 0.05


def test_foam_appears_exactly_where_the_jacobian_folds(scene):
    params = SeaParams(extent="PATCH", waves=32, resolution=128, size=120.0, choppiness=2.5, wind_speed=14.0, seed=3)
    obj = sea_object.create_sea(scene.collection, params)
    scene.frame_set(20)
    foam = sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM)
    _pos, f = reference(params, 20)
    J = W.jacobian(f).ravel()
    threshold = sea_object.foam_threshold(params)  # automatic: Monahan's whitecaps at 14 m/s
    want = node_groups.waves.foam_amount(J, threshold, params.foam_softness)
    assert 0.001 < np.mean(threshold > J) < 0.5
    assert np.max(np.abs(foam - want)) < 1e-3
    clear = np.abs(J - threshold) > 1e-3
    assert np.array_equal((foam > 0)[clear], (threshold > J)[clear])


def test_lingering_foam_in_nodes_matches_numpy(scene, tmp_path):
    """Foam that outlives its crest (foam_fade): nodes and numpy agree on any single frame, and
    no frame needs the frames before it."""
    params = SeaParams(
        extent="PATCH",
        waves=16,
        resolution=48,
        size=60.0,
        choppiness=2.5,
        wind_speed=14.0,
        seed=3,
        foam_fade=1.5,
        foam_history=5,
        foam_auto=False,  # one threshold with and without the memory
    )
    obj = sea_object.create_sea(scene.collection, params)
    scene.frame_set(37)  # straight to the frame: no history is needed
    foam = sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM)
    xs = W.grid_coordinates(params.size, params.resolution)
    fps = scene.render.fps / scene.render.fps_base
    threshold = sea_object.foam_threshold(params)
    want = W.foam_grid(W.as_stored(W.make_waves(params)), xs, xs, W.sim_time(params, 37 / fps), params, threshold)
    assert np.max(np.abs(foam - want.ravel())) < 1e-3
    _pos, f = reference(params, 37)
    now = node_groups.waves.foam_amount(W.jacobian(f).ravel(), threshold, params.foam_softness)
    assert np.all(foam >= now - 1e-4) and np.mean(foam > now + 0.05) > 0.01  # it lingers
    obj.seawater.foam_fade = 0.0  # no memory: back to the fold itself
    assert np.max(np.abs(sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM) - now)) < 1e-3


def test_height_attribute_and_uvs_for_the_shader(scene):
    obj = add(scene, waves=8, resolution=16)
    h = sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_HEIGHT)
    z = sea_object.evaluated_positions(obj)[:, 2]
    assert np.allclose(h, z, atol=1e-6)
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    me = ev.data
    uv = np.empty(len(me.loops) * 2, np.float32)
    me.uv_layers[node_groups.sea.UV_MAP].data.foreach_get("uv", uv)
    corner_vertex = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("vertex_index", corner_vertex)
    # UV = rest position / size + 1/2: (0, 0) at the (-x, -y) corner, (1, 1) at the (+x, +y) one
    xs = W.grid_coordinates(200.0, 16)
    X, Y = np.meshgrid(xs, xs, indexing="ij")
    rest = np.stack([X.ravel(), Y.ravel()], -1)[corner_vertex]
    assert np.max(np.abs(uv.reshape(-1, 2) - (rest / 200.0 + 0.5))) < 1e-6
    assert uv.min() == 0.0 and uv.max() == 1.0
    # the pure height field folds nowhere: Jacobian 1, and no foam at the default threshold
    assert np.all(sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_JACOBIAN) == 1.0)
    assert np.all(sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM) == 0.0)


def test_editing_a_setting_updates_the_sea_in_place(scene):
    obj = add(scene, waves=8, resolution=32)
    groups = sorted(g.name for g in bpy.data.node_groups)
    objects = len(bpy.data.objects)
    before = sea_object.evaluated_positions(obj)
    obj.seawater.wind_speed = 15.0
    obj.seawater.resolution = 40
    after = sea_object.evaluated_positions(obj)
    assert after.shape == (40 * 40, 3)
    assert np.max(np.abs(after - reference(sea_object.params_of(obj), 1)[0])) < 1e-4
    assert np.max(np.abs(after[:, 2])) > np.max(np.abs(before[:, 2]))
    assert sorted(g.name for g in bpy.data.node_groups) == groups
    assert len(bpy.data.objects) == objects


def test_two_seas_keep_independent_settings(scene):
    a = add(scene, waves=8, resolution=16, seed=1)
    b = add(scene, waves=8, resolution=16, seed=2)
    za = sea_object.evaluated_positions(a)[:, 2].copy()
    b.seawater.wind_speed = 20.0
    assert a.seawater.wind_speed == 8.0
    assert np.array_equal(sea_object.evaluated_positions(a)[:, 2], za)
    assert not np.allclose(sea_object.evaluated_positions(b)[:, 2], za)


def test_a_bad_combination_is_reported_and_the_last_sea_kept(scene):
    obj = add(scene, waves=8, resolution=16, max_wavelength=200.0)  # an automatic band always fits
    before = sea_object.evaluated_positions(obj)
    obj.seawater.min_wavelength = 500.0  # above max_wavelength
    assert obj.seawater.error.startswith("min_wavelength")
    assert np.array_equal(sea_object.evaluated_positions(obj), before)


def counts():
    return len(bpy.data.objects), len(bpy.data.meshes)


def test_a_grid_too_big_for_memory_is_refused_before_anything_exists(scene, monkeypatch):
    from seawater_addon.core import params

    monkeypatch.setattr(params, "available_memory", lambda: 50 * 2**20)
    before = counts()
    with pytest.raises(ParameterError, match="resolution: a 1024x1024 grid needs"):
        sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=1024))
    # In background mode an operator's error report surfaces as RuntimeError.
    with pytest.raises(RuntimeError, match="resolution: a 1024x1024 grid needs about 160 MiB, more than the 50 MiB"):
        bpy.ops.seawater.add_sea(extent="PATCH", resolution=1024)
    assert counts() == before


def test_a_failure_half_way_leaves_no_half_built_sea(scene, monkeypatch):
    def broken(obj, params):
        raise RuntimeError("disk on fire")

    monkeypatch.setattr(sea_object, "apply_params", broken)
    before = counts()
    with pytest.raises(RuntimeError, match="disk on fire"):
        sea_object.create_sea(scene.collection, SeaParams(extent="PATCH", resolution=8))
    assert counts() == before


def test_add_sea_operator_creates_a_shaded_sea(scene):
    assert bpy.ops.seawater.add_sea(extent="PATCH", resolution=32, waves=4) == {"FINISHED"}
    obj = bpy.context.active_object
    assert sea_object.is_sea(obj) and obj.seawater.resolution == 32
    assert obj.active_material is not None and obj.active_material.node_tree.nodes.get("SeaWater Surface")


def test_fast_playback_writes_the_same_surface_as_the_nodes(scene):
    from seawater_addon.blender.sea import fast_playback

    obj = add(scene, waves=24, resolution=96, choppiness=0.9, seed=9)
    scene.frame_set(17)
    nodes = sea_object.evaluated_positions(obj).copy()
    obj.seawater.playback = "NUMPY"
    prev = fast_playback.preview_of(obj)
    assert prev is not None and prev.hide_render and not obj.modifiers["SeaWater"].show_viewport
    assert obj.modifiers["SeaWater"].show_render  # renders keep the portable path
    scene.frame_set(17)
    fast = sea_object.evaluated_positions(prev)
    assert np.max(np.abs(fast - nodes)) < 1e-4
    scene.frame_set(30)  # the handler follows the timeline
    assert np.max(np.abs(sea_object.evaluated_positions(prev) - reference(sea_object.params_of(obj), 30)[0])) < 1e-4
    obj.seawater.playback = "NODES"
    assert fast_playback.preview_of(obj) is None and obj.modifiers["SeaWater"].show_viewport


def test_fast_playback_of_the_pure_height_field(scene):
    from seawater_addon.blender.sea import fast_playback

    obj = add(scene, waves=16, resolution=48, choppiness=0.0, seed=5)
    obj.seawater.playback = "NUMPY"
    scene.frame_set(9)
    fast = sea_object.evaluated_positions(fast_playback.preview_of(obj))
    assert np.max(np.abs(fast - reference(sea_object.params_of(obj), 9)[0])) < 1e-4


def test_a_duplicated_sea_edits_independently(scene):
    obj = add(scene, waves=8, resolution=16, seed=3)
    copy = obj.copy()
    copy.data = obj.data.copy()  # Shift+D duplicates the mesh, i.e. the wave table
    scene.collection.objects.link(copy)
    z = sea_object.evaluated_positions(obj)[:, 2].copy()
    copy.seawater.wind_speed = 18.0
    assert obj.seawater.wind_speed == 8.0
    assert np.array_equal(sea_object.evaluated_positions(obj)[:, 2], z)
    assert np.max(np.abs(sea_object.evaluated_positions(copy)[:, 2])) > np.max(np.abs(z))


def test_a_sea_appended_from_another_file_is_the_same_sea(scene, tmp_path):
    obj = add(scene, waves=8, resolution=16, seed=6, choppiness=0.5)
    want = sea_object.evaluated_positions(obj).copy()
    path = tmp_path / "library.blend"
    bpy.data.libraries.write(str(path), {obj}, fake_user=True)
    name = obj.name
    bpy.data.objects.remove(obj)
    with bpy.data.libraries.load(str(path), link=False) as (_src, dst):
        dst.objects = [name]
    appended = dst.objects[0]
    scene.collection.objects.link(appended)
    assert sea_object.is_sea(appended)
    assert np.max(np.abs(sea_object.evaluated_positions(appended) - want)) < 1e-6
    from seawater_addon.blender.sea import migrate

    migrate.merge_duplicates()  # also runs on file load and when a sea is added
    assert not any(g.name.endswith(".001") for g in bpy.data.node_groups if g.name.startswith("SeaWater"))
    assert appended.modifiers["SeaWater"].node_group.name == "SeaWater Sea"
    assert np.max(np.abs(sea_object.evaluated_positions(appended) - want)) < 1e-6


def test_fast_playback_foam_matches_the_nodes_and_is_skipped_when_not_shown(scene):
    from seawater_addon.blender.look import shading
    from seawater_addon.blender.sea import fast_playback

    params = SeaParams(extent="PATCH", waves=24, resolution=64, size=60.0, choppiness=2.5, wind_speed=14.0, seed=3)
    obj = sea_object.create_sea(scene.collection, params, material=shading.sea_material(params))
    scene.frame_set(12)
    nodes_foam = sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM).copy()
    assert nodes_foam.max() > 0.5  # breaking crests in view
    obj.seawater.playback = "NUMPY"
    prev = fast_playback.preview_of(obj)
    assert fast_playback.shows_foam(obj)
    scene.frame_set(12)
    assert np.max(np.abs(sea_object.evaluated_attribute(prev, node_groups.sea.ATTR_FOAM) - nodes_foam)) < 1e-3
    shading.surface_node(obj.active_material).inputs["Foam"].default_value = 0.0
    assert not fast_playback.shows_foam(obj)  # the preview stops paying for foam nobody sees
    scene.frame_set(20)
    assert np.max(np.abs(sea_object.evaluated_positions(prev) - reference(params, 20)[0])) < 1e-4


def share_above_mean(obj):
    """The share of the evaluated surface's horizontal area that lies above the mean level."""
    depsgraph = bpy.context.evaluated_depsgraph_get()
    ev = obj.evaluated_get(depsgraph)
    me = ev.to_mesh()
    try:
        co = np.empty(len(me.vertices) * 3, np.float64)
        me.vertices.foreach_get("co", co)
        me.calc_loop_triangles()
        tris = np.empty(len(me.loop_triangles) * 3, np.int64)
        me.loop_triangles.foreach_get("vertices", tris)
    finally:
        ev.to_mesh_clear()
    p = co.reshape(-1, 3)[tris.reshape(-1, 3)]  # (T, 3 corners, xyz)
    e1, e2 = p[:, 1, :2] - p[:, 0, :2], p[:, 2, :2] - p[:, 0, :2]
    area = 0.5 * np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    return float(area[p[:, :, 2].mean(1) > 0.0].sum() / area.sum())


@pytest.mark.parametrize("choppiness", [0.0, 0.9])
def test_choppiness_sharpens_the_crests_not_the_troughs(scene, choppiness):
    """Hand-derived for one Gerstner wave h = A cos(theta), offset -lambda A sin(theta) along k:
    the crest (|theta| < pi/2) spans pi/k - 2 lambda A of each wavelength 2 pi/k, so the surface
    above the mean covers 1/2 - lambda A k / pi of the area (the troughs the rest: they flatten)."""
    params = SeaParams(
        extent="PATCH",
        tile=True,  # a whole number of wavelengths across the patch
        waves=1,
        size=200.0,
        resolution=512,
        wind_speed=12.0,
        min_wavelength=20.0,  # one 22 m wave, steepness A k = 0.10
        max_wavelength=40.0,
        choppiness=choppiness,
        seed=5,
    )
    obj = sea_object.create_sea(scene.collection, params)
    ws = W.make_waves(params)
    steepness = float(ws.amplitude[0] * ws.k[0])
    assert choppiness * steepness < 1.0 and steepness > 0.05  # steep, but no wave folds
    want = 0.5 - choppiness * steepness / np.pi
    assert share_above_mean(obj) == pytest.approx(want, abs=0.004)  # measured: 0.4999 and 0.4714
