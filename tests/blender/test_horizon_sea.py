"""The horizon sea (extent HORIZON): levels around the camera, welded, reaching the horizon."""

import math

import bpy
import numpy as np
import pytest
from horizon_view import missing_sea
from mathutils import Euler

from seawater_addon.blender import compat
from seawater_addon.blender.sea import camera_follow, derive, sea_object
from seawater_addon.core import lod
from seawater_addon.core.params import SeaParams
from seawater_addon.node_library import node_groups


@pytest.fixture
def camera(scene):
    data = bpy.data.cameras.new("Horizon Camera")
    cam = bpy.data.objects.new("Horizon Camera", data)
    scene.collection.objects.link(cam)
    old = scene.camera
    scene.camera = cam
    yield cam
    scene.camera = old


def horizon_sea(scene, **kw):
    obj = sea_object.create_sea(scene.collection, SeaParams(**{"waves": 8, "detail": 120.0, **kw}))
    camera_follow.update_inputs(obj, scene)
    return obj


def read_evaluated(obj, read):
    """read(mesh) on the object's evaluated mesh."""
    dg = bpy.context.evaluated_depsgraph_get()
    dg.update()
    ev = obj.evaluated_get(dg)
    try:
        return read(ev.to_mesh())
    finally:
        ev.to_mesh_clear()


def positions(me):
    co = np.empty(len(me.vertices) * 3, np.float32)
    me.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def _geometry(me):
    edges = np.empty(len(me.edges) * 2, np.int32)
    me.edges.foreach_get("vertices", edges)
    loop_edges = np.empty(len(me.loops), np.int32)
    me.loops.foreach_get("edge_index", loop_edges)
    faces_per_edge = np.bincount(loop_edges, minlength=len(me.edges))
    return positions(me), edges.reshape(-1, 2), faces_per_edge


def evaluated_mesh(obj):
    return read_evaluated(obj, _geometry)


CAMERAS = [  # location, rotation (degrees), lens
    ((0.0, 0.0, 1.5), (90.0, 0.0, 30.0), 10.0),
    ((3600.0, 0.0, 30.0), (85.0, 0.0, 0.0), 50.0),
    ((91_234.5, -70_321.25, 1000.0), (80.0, 20.0, 200.0), 200.0),
    ((-55_000.0, 12_345.0, 300.0), (70.0, 0.0, -120.0), 35.0),
]


@pytest.mark.parametrize("where", CAMERAS[1:])
def test_levels_meet_with_no_crack(scene, camera, full_hd, where):
    """Every edge with one face inside the sea (a level's rim, or the hole it fits in) coincides
    exactly with a one-face edge of the neighbouring level, end for end: no crack and no
    T-junction. Only the sea's outer rim is left unmatched, and the edges of what cull_behind
    and cull_sides cut away outside the view, and no edge has three faces."""
    camera.location, rot, camera.data.lens = where
    camera.rotation_euler = Euler([math.radians(a) for a in rot])
    sea = horizon_sea(scene)
    co, edges, faces = evaluated_mesh(sea)
    assert faces.max() <= 2
    rim = edges[faces == 1]
    a, b = co[rim[:, 0], :2], co[rim[:, 1], :2]
    keep = np.linalg.norm(a - b, axis=1) > 0  # a collapsed vertex leaves zero-length edges
    a, b = a[keep], b[keep]
    key = np.sort(np.stack([a, b], axis=1).view(np.dtype((np.void, 8))).reshape(-1, 2), axis=1)
    seg, count = np.unique(key, axis=0, return_counts=True)
    assert count.max() <= 2
    single = seg[count == 1].view(np.float32).reshape(-1, 4)
    mid = 0.5 * (single[:, :2] + single[:, 2:]) - np.array(camera.location[:2])
    cheb = np.abs(mid).max(axis=1)
    layout = lod.layout(camera.location.z, 120.0, camera_follow.pixel_angle(scene, camera), 1.0)
    seen = _in_view(scene, camera, np.column_stack([mid + np.array(camera.location[:2]), np.zeros(len(mid))]))
    near = cheb[seen]
    assert (near > 0.95 * layout.reach).all(), f"an unmatched edge {near.min():.1f} m from the camera: a crack"
    pairs = seg[count == 2].view(np.float32).reshape(-1, 4)
    middle = 0.5 * (pairs[:, :2] + pairs[:, 2:])
    matched = _in_view(scene, camera, np.column_stack([middle, np.zeros(len(middle))])).sum()
    assert matched >= 5, matched  # the seams were there to be matched, in view (9 through 200 mm)
    assert len(co) <= 400_000


def _in_front(camera, offsets):
    """Which offsets from the camera (metres, rows of xyz) lie in front of its image plane."""
    forward = -np.array(camera.matrix_world.to_3x3().col[2])
    return offsets @ forward > 0.0


@pytest.mark.parametrize(
    "where, kept",
    [
        (((50.0, -20.0, 2.0), (88.0, 0.0, 40.0), 50.0), (0.5, 0.7)),  # level: the far half goes
        (((50.0, -20.0, 300.0), (0.0, 0.0, 0.0), 50.0), (1.0, 1.0)),  # straight down: all of it stays
        (((-3000.0, 700.0, 30.0), (60.0, 25.0, 200.0), 10.0), (0.5, 0.85)),  # pitched, rolled, wide
    ],
)
def test_the_sea_behind_the_camera_goes_and_all_in_front_stays(scene, camera, full_hd, where, kept):
    """cull_behind: every vertex of the whole sea in front of the camera's image plane (as
    displaced) is a vertex of the culled sea, at the same place; from a level camera about 40%
    of the vertices go; a camera looking straight down keeps them all."""
    camera.location, rot, camera.data.lens = where
    camera.rotation_euler = Euler([math.radians(a) for a in rot])
    whole = read_evaluated(horizon_sea(scene, cull_behind=False), positions)
    culled = read_evaluated(horizon_sea(scene, cull_sides=False), positions)
    assert kept[0] * len(whole) <= len(culled) <= kept[1] * len(whole)
    front = whole[_in_front(camera, whole - np.array(camera.location))]
    assert np.isin(_key(front), _key(culled)).all()


def _key(co):
    return co.round(3).view(np.dtype((np.void, 12))).ravel()


def _in_view(scene, camera, co):
    """Which points (rows of xyz, world space) Blender's own projection of the camera puts inside
    the frame: its projection matrix, with the lens, sensor fit, aspect and shift."""
    r = scene.render
    project = (
        camera.calc_matrix_camera(
            bpy.context.evaluated_depsgraph_get(),
            x=r.resolution_x,
            y=r.resolution_y,
            scale_x=r.pixel_aspect_x,
            scale_y=r.pixel_aspect_y,
        )
        @ camera.matrix_world.inverted()
    )
    clip = np.column_stack([co, np.ones(len(co))]) @ np.array(project).T
    w = clip[:, 3]
    ndc = clip[:, :2] / np.where(w > 0, w, 1.0)[:, None]
    return (w > 0) & (np.abs(ndc) <= 1.0).all(axis=1)


@pytest.mark.parametrize(
    "where, size, kept",
    [
        (((50.0, -20.0, 2.0), (88.0, 0.0, 40.0), 50.0, (0.0, 0.0)), (1920, 1080), (0.35, 0.55)),
        (((-3000.0, 700.0, 30.0), (60.0, 25.0, 200.0), 10.0, (0.0, 0.0)), (1920, 1080), (0.6, 0.85)),
        (((400.0, 400.0, 300.0), (70.0, 0.0, -30.0), 200.0, (0.0, 0.0)), (1920, 1080), (0.1, 0.35)),
        (((0.0, 0.0, 5.0), (85.0, -10.0, 120.0), 35.0, (0.2, -0.1)), (1080, 1920), (0.28, 0.5)),
    ],
)
def test_the_sea_beside_the_view_goes_and_all_in_view_stays(scene, camera, full_hd, where, size, kept):
    """cull_sides: every vertex of the whole sea (as displaced) that Blender's projection of the
    camera puts in the frame is a vertex of the culled sea, at the same place, for level, rolled
    and pitched, wide, telephoto, portrait and shifted views; the kept share is of the sea
    cull_behind alone keeps."""
    camera.location, rot, camera.data.lens, (camera.data.shift_x, camera.data.shift_y) = where
    camera.rotation_euler = Euler([math.radians(a) for a in rot])
    scene.render.resolution_x, scene.render.resolution_y = size
    whole = read_evaluated(horizon_sea(scene, cull_behind=False), positions)
    behind = read_evaluated(horizon_sea(scene, cull_sides=False), positions)
    culled = read_evaluated(horizon_sea(scene), positions)
    assert kept[0] * len(behind) <= len(culled) <= kept[1] * len(behind)
    seen = whole[_in_view(scene, camera, whole)]
    assert len(seen) > 300
    assert np.isin(_key(seen), _key(culled)).all()


def test_a_panoramic_camera_keeps_the_sea_behind_it(scene, camera, full_hd):
    """A panoramic camera sees all around: cull_behind leaves it the whole levels. An orthographic
    one, a lens that is animated and a scene camera switched by markers keep the sea beside the
    view (cull_sides is for a frame that stays as it was read)."""
    camera.location, camera.rotation_euler = (0.0, 0.0, 2.0), Euler((math.radians(88.0), 0.0, 0.0))
    whole = read_evaluated(horizon_sea(scene, cull_behind=False), positions)
    camera.data.type = "PANO"
    sea = horizon_sea(scene)
    assert len(read_evaluated(sea, positions)) == len(whole)
    camera.data.type = "PERSP"
    derive.on_depsgraph_update(scene, None)
    assert len(read_evaluated(sea, positions)) < 0.5 * len(whole)
    behind = read_evaluated(horizon_sea(scene, cull_sides=False), positions)
    assert len(read_evaluated(sea, positions)) < 0.8 * len(behind)
    # An orthographic camera's side planes are not through it: it keeps the sea beside its view.
    camera.data.type = "ORTHO"
    derive.on_depsgraph_update(scene, None)
    assert len(read_evaluated(sea, positions)) == len(behind)
    # Nor does a camera whose lens is animated: its frame is read once, not per frame.
    camera.data.type = "PERSP"
    camera.data.keyframe_insert("lens", frame=1)
    derive.on_depsgraph_update(scene, None)
    assert len(read_evaluated(sea, positions)) == len(behind)
    camera.data.animation_data_clear()
    # Nor a scene camera that markers switch.
    marker = scene.timeline_markers.new("cut", frame=10)
    marker.camera = camera
    derive.on_depsgraph_update(scene, None)
    assert len(read_evaluated(sea, positions)) == len(behind)
    scene.timeline_markers.remove(marker)
    derive.on_depsgraph_update(scene, None)
    assert len(read_evaluated(sea, positions)) < 0.8 * len(behind)


def test_a_world_point_keeps_its_height_while_the_camera_moves(scene, camera):
    camera.location = (10.0, 20.0, 30.0)
    sea = horizon_sea(scene)
    before, _, _ = evaluated_mesh(sea)
    camera.location = (10.37, 20.21, 30.0)
    after, _, _ = evaluated_mesh(sea)
    key = lambda co: {(round(float(x), 3), round(float(y), 3)): float(z) for x, y, z in co}  # noqa: E731
    a, b = key(before), key(after)
    near = [p for p in a if math.hypot(p[0] - 10.0, p[1] - 20.0) < 2000.0]
    common = [p for p in near if p in b]
    assert len(common) > 0.5 * len(near)  # all but the morphing rims and the edge the snap moved
    dz = np.array([b[p] - a[p] for p in common])
    # The curve of the earth moves with the camera (0.4 m at 2 km: 1e-4 m); the fade of waves
    # shorter than the local spacing changes smoothly. No vertex jumps.
    assert np.abs(dz).max() < 5e-3


@pytest.fixture
def full_hd(scene):
    """A 1920x1080 render for the test's length (a scene another test made current keeps its own)."""
    r = scene.render
    saved = r.resolution_x, r.resolution_y, r.resolution_percentage
    r.resolution_x, r.resolution_y, r.resolution_percentage = 1920, 1080, 100
    yield
    r.resolution_x, r.resolution_y, r.resolution_percentage = saved


@pytest.mark.parametrize("height", [2.0, 300.0])
def test_the_slope_the_geometry_drops_is_handed_to_the_shader(scene, camera, full_hd, height):
    """Each vertex's "slope lost" attribute is the mean-square slope its geometry no longer
    carries: sum of A^2 k^2 / 2 (1 - w^2) over the waves, w the smoothstep that takes a wave
    out between 4 and 2 local spacings per wavelength, the local spacing s0 or 2 d / n at
    Chebyshev distance d (Bruneton et al. 2010, section 4; derived here by hand). At 300 m the
    shortest waves are faded out of every level and skipped: they are lost everywhere."""
    from seawater_addon.blender.sea.sea_object import node_groups as ng

    camera.location = (123.0, -45.0, height)
    camera.rotation_euler = Euler((math.radians(80.0), 0.0, 0.0))
    camera.data.lens = 50.0
    sea = horizon_sea(scene, waves=16)
    table = sea.data.attributes
    amp, kx, ky = (np.array([d.value for d in table[c].data]) for c in ("amplitude", "kx", "ky"))
    wavelength = 2.0 * math.pi / np.hypot(kx, ky)
    variance = 0.5 * amp**2 * (kx**2 + ky**2)
    layout = lod.layout(height, 120.0, camera_follow.pixel_angle(scene, camera), sea.seawater.min_wavelength)
    assert (wavelength < 2.0 * layout.s0).sum() > (3 if height > 100 else -1)  # some waves are skipped

    def read(me):
        lost = np.empty(len(me.vertices), np.float32)
        me.attributes[ng.sea.ATTR_LOST_SLOPE].data.foreach_get("value", lost)
        return positions(me), lost

    co, lost = read_evaluated(sea, read)
    xy = co[:, :2].astype(np.float64)  # choppiness 0: the rest positions
    pick = np.random.default_rng(7).choice(len(xy), min(4000, len(xy)), replace=False)
    d = np.abs(xy[pick] - np.array(camera.location[:2])).max(axis=1)
    spacing = np.maximum(layout.s0, 2.0 * d / layout.n)
    t = np.clip((wavelength[None, :] / spacing[:, None] - 2.0) / 2.0, 0.0, 1.0)
    w = t * t * (3.0 - 2.0 * t)
    want = (variance * (1.0 - w * w)).sum(axis=1)
    np.testing.assert_allclose(lost[pick], want, rtol=2e-3, atol=2e-4 * variance.sum())
    assert want.min() < 0.05 * variance.sum() or height > 100  # near the camera little is lost ...
    assert want.max() > 0.95 * variance.sum()  # ... and far away nearly all of it


@pytest.mark.parametrize("where", CAMERAS)
def test_every_pixel_below_the_horizon_is_sea(scene, camera, where):
    """Film transparent, Cycles, one sample: a pixel whose view ray dips below the horizon (the
    spherical earth's, plus two pixels) is opaque."""
    camera.location, rot, camera.data.lens = where
    camera.rotation_euler = Euler([math.radians(a) for a in rot])
    camera.data.clip_end = lod.clip_end_needed(camera.location.z)
    sea = horizon_sea(scene)
    r = scene.render
    w, h = 48, 27
    old = (r.resolution_x, r.resolution_y, r.resolution_percentage)
    r.resolution_x, r.resolution_y, r.resolution_percentage = w, h, 100
    derive.update_sea(sea, scene)  # the pixel angle of this resolution
    try:
        below, missing = missing_sea(scene, w, h)
    finally:
        r.resolution_x, r.resolution_y, r.resolution_percentage = old
    assert below > 0
    assert missing == 0, f"{missing} of {below} pixels below the horizon show no sea"


def test_add_sea_fits_blender_s_default_clip_end_and_says_so(scene, camera):
    camera.location = (0.0, 0.0, 2.0)
    camera.data.clip_end = 100.0
    result = bpy.ops.seawater.add_sea()
    assert result == {"FINISHED"}
    assert camera.data.clip_end == lod.clip_end_needed(2.0)
    sea = bpy.context.active_object
    assert sea.seawater.extent == "HORIZON"
    assert camera_follow.clip_shortfall(sea, scene) is None


def test_the_panel_s_fix_moves_an_artist_s_clip_end(scene, camera):
    camera.location = (0.0, 0.0, 30.0)
    camera.data.clip_end = 800.0  # the artist's own: add_sea leaves it
    assert bpy.ops.seawater.add_sea() == {"FINISHED"}
    sea = bpy.context.active_object
    assert camera.data.clip_end == 800.0
    clip, horizon = camera_follow.clip_shortfall(sea, scene)
    assert clip == 800.0 and horizon == pytest.approx(lod.horizon_distance(30.0))
    assert bpy.ops.seawater.fit_clip() == {"FINISHED"}
    assert camera.data.clip_end >= lod.horizon_distance(30.0)
    assert camera_follow.clip_shortfall(sea, scene) is None


def test_the_pixel_angle_follows_the_lens(scene, camera):
    camera.data.lens = 50.0
    sea = horizon_sea(scene)
    mod = sea_object.sea_modifier(sea)
    ident = sea_object.node_groups.groups.socket_identifier(mod.node_group, "Pixel Angle")
    first = sea_object.compat.modifier_input(mod, ident)
    camera.data.lens = 100.0
    bpy.context.evaluated_depsgraph_get().update()  # the depsgraph handler sees the camera edit
    derive.on_depsgraph_update(scene, None)
    assert sea_object.compat.modifier_input(mod, ident) == pytest.approx(first / 2, rel=0.01)


def test_a_scene_file_sea_is_sized_for_its_render(root):
    """The batch path fits the horizon sea to the scene file's resolution, as the panel's sea is
    fitted to the artist's: at 320 px a 28 mm lens is 2 tan(32.7 deg) / 320 = 4.0e-3 rad a pixel."""
    from seawater_addon.blender.batch import scene_build
    from seawater_addon.core.scene_file import parse_scene

    spec = parse_scene(
        {"camera": {"lens": 28.0}, "sea": {"waves": 4}, "render": {"resolution": [320, 180]}}, "fit.toml"
    )
    scene = scene_build.build_scene(spec)
    try:
        sea = next(o for o in scene.objects if sea_object.is_sea(o))
        mod = sea_object.sea_modifier(sea)
        ident = sea_object.node_groups.groups.socket_identifier(mod.node_group, "Pixel Angle")
        want = 2.0 * math.tan(math.atan(18.0 / 28.0)) / 320.0
        assert sea_object.compat.modifier_input(mod, ident) == pytest.approx(want, rel=1e-3)
    finally:
        bpy.data.scenes.remove(scene)


def test_an_edit_takes_the_view_of_the_sea_s_own_scene(scene, camera, full_hd):
    """A script's context scene may be another: editing a sea in its own scene gives it that
    scene's camera frame (a 35 mm lens: tangent 18/35 = 0.514), not the context scene's."""
    camera.data.lens = 50.0  # the context scene's camera: tangent 0.36
    other = bpy.data.scenes.new("Other Sea Scene")
    try:
        data = bpy.data.cameras.new("Other Camera")
        data.lens = 35.0
        cam = bpy.data.objects.new("Other Camera", data)
        other.collection.objects.link(cam)
        other.camera = cam
        other.render.resolution_x, other.render.resolution_y = 1920, 1080
        sea = sea_object.create_sea(other.collection, SeaParams(waves=4))
        sea.seawater.cull_sides = True  # the update callback, with the context scene
        mod = sea_object.sea_modifier(sea)
        ident = node_groups.groups.socket_identifier(mod.node_group, "View Max")
        assert compat.modifier_input(mod, ident)[0] == pytest.approx(18.0 / 35.0, rel=1e-4)
    finally:
        for obj in list(other.collection.objects):
            bpy.data.objects.remove(obj)
        bpy.data.scenes.remove(other)
