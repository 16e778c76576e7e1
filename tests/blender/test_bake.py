"""Baking a sea: the baked surface is the live one, it plays from a saved file, and a
bake that cannot be kept is refused before anything is written."""

import math

import bpy
import numpy as np
import pytest

from seawater_addon.blender.sea import camera_follow, sea_bake, sea_object
from seawater_addon.core import bake_plan
from seawater_addon.core.params import ParameterError, SeaParams


@pytest.fixture
def sea(scene):
    obj = sea_object.create_sea(
        scene.collection, SeaParams(extent="PATCH", resolution=24, waves=8, choppiness=0.6, seed=4)
    )
    bpy.context.view_layer.objects.active = obj
    scene.frame_start, scene.frame_end = 1, 6
    yield obj
    if sea_bake.is_baked(obj):
        bpy.ops.seawater.free_bake()
    scene.frame_start, scene.frame_end = 1, 250


def _live(scene, obj, frames):
    out = {}
    for f in frames:
        scene.frame_set(f)
        out[f] = sea_object.evaluated_positions(obj).copy()
    return out


def test_the_baked_sea_is_the_live_sea_and_ignores_later_edits(scene, sea):
    live = _live(scene, sea, (2, 5))
    assert np.abs(live[2] - live[5]).max() > 0.01  # the frames differ: a real animation
    assert bpy.ops.seawater.bake_sea() == {"FINISHED"}
    assert sea_bake.is_baked(sea) and not sea_bake.is_stale(sea)
    baked = _live(scene, sea, (2, 5))
    for f in (2, 5):
        assert np.array_equal(baked[f], live[f])
    sea.seawater.wind_speed = 15.0  # the bake keeps playing what was baked, and says it is stale
    assert sea_bake.is_stale(sea)
    assert np.array_equal(_live(scene, sea, (5,))[5], live[5])
    assert bpy.ops.seawater.free_bake() == {"FINISHED"}
    assert not sea_bake.is_baked(sea)
    assert np.abs(_live(scene, sea, (5,))[5] - live[5]).max() > 0.01  # live again, with the new wind


def test_a_packed_bake_plays_from_the_saved_file(scene, sea, tmp_path):
    unbaked = tmp_path / "unbaked.blend"
    bpy.data.libraries.write(str(unbaked), {sea})  # the sea and what it uses, not the session's other tests
    assert bpy.ops.seawater.bake_sea() == {"FINISHED"}
    scene.frame_set(4)
    want = sea_object.evaluated_positions(sea).copy()
    path = tmp_path / "baked.blend"
    bpy.data.libraries.write(str(path), {sea})
    # What the bake adds to the file, against the estimate that refuses bakes too big to keep. It
    # leaves out each frame's few fixed bytes: measured 146-148 kB against 138 kB at 24^2 x 6
    # frames in 4.5, 5.0 and 5.2. (Measured against the whole file, the groups' growth hid it.)
    grown = path.stat().st_size - unbaked.stat().st_size
    assert 0.8 * bake_plan.bake_bytes(24 * 24, 6) < grown < 1.25 * bake_plan.bake_bytes(24 * 24, 6)
    bpy.ops.seawater.free_bake()
    # the file's copy of the sea, appended: its bake comes with it, packed in the modifier
    with bpy.data.libraries.load(str(path)) as (_src, dst):
        dst.objects = [sea.name]
    copy = dst.objects[0]
    scene.collection.objects.link(copy)
    sea.hide_viewport = True
    scene.frame_set(4)
    assert np.array_equal(sea_object.evaluated_positions(copy), want)
    copy.seawater.wind_speed = 15.0  # still the baked frames: not the live sea
    assert np.array_equal(sea_object.evaluated_positions(copy), want)


def test_bakes_that_cannot_be_kept_are_refused(scene, sea):
    scene.frame_end = 200_000  # 24^2 vertices x 200k frames: ~2.6 GiB
    with pytest.raises(RuntimeError, match=r"target: expected a packed bake under 2.0 GiB"):
        bpy.ops.seawater.bake_sea()
    assert not sea_bake.is_baked(sea)
    with pytest.raises(ParameterError, match=r"directory: expected .* free"):
        bake_plan.check_bake(1024 * 1024, 1, 250, "DISK", free_bytes=2**20)
    with pytest.raises(ParameterError, match=r"frame range: expected first <= last"):
        bake_plan.check_bake(64, 10, 5, "PACKED")


def test_the_estimate_is_a_bound_on_a_measured_bake():
    # 1025^2 vertices, 12 frames, choppy: 248 MB measured in a packed .blend (docs/benchmarks.md)
    assert 248e6 <= bake_plan.bake_bytes(1025 * 1025, 12) <= 2 * 248e6


def test_a_disk_bake_writes_into_the_chosen_folder_and_plays_the_live_sea(scene, sea, tmp_path):
    live = _live(scene, sea, (3,))
    folder = tmp_path / "bake"
    assert bpy.ops.seawater.bake_sea(target="DISK", directory=str(folder)) == {"FINISHED"}
    assert any(folder.rglob("*")), "nothing written to the bake folder"
    assert np.array_equal(_live(scene, sea, (3,))[3], live[3])


def test_a_disk_bake_of_an_unsaved_file_needs_a_folder(scene, sea):
    assert not bpy.data.filepath
    with pytest.raises(RuntimeError, match=r"directory: expected a folder for the bake"):
        bpy.ops.seawater.bake_sea(target="DISK")
    assert not sea_bake.is_baked(sea)


def test_free_bake_on_an_unbaked_sea_says_there_is_nothing_to_free(sea):
    assert not sea_bake.is_baked(sea)
    with pytest.raises(RuntimeError, match="has no bake to free"):
        bpy.ops.seawater.free_bake()


@pytest.fixture
def moving_camera(scene):
    """The scene's camera for a test: 8 m up at frame 1, 30 m up and 40 m on at frame 4."""
    old = scene.camera, scene.render.resolution_x, scene.render.resolution_y
    cam = bpy.data.objects.new("Bake Camera", bpy.data.cameras.new("Bake Camera"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    scene.render.resolution_x, scene.render.resolution_y = 160, 90  # small levels: a quick bake
    cam.rotation_euler = (math.radians(80.0), 0.0, 0.0)
    for frame, where in ((1, (0.0, 0.0, 8.0)), (4, (40.0, 15.0, 30.0))):
        cam.location = where
        cam.keyframe_insert("location", frame=frame)
    yield cam
    scene.camera, scene.render.resolution_x, scene.render.resolution_y = old
    bpy.data.cameras.remove(cam.data)


def test_a_horizon_sea_bakes_along_the_camera_s_animation(scene, moving_camera, tmp_path):
    obj = sea_object.create_sea(scene.collection, SeaParams(extent="HORIZON", waves=6, choppiness=0.6, seed=4))
    camera_follow.update_inputs(obj, scene)
    bpy.context.view_layer.objects.active = obj
    scene.frame_start, scene.frame_end = 1, 4
    try:
        live = _live(scene, obj, (1, 3, 4))
        # The levels follow the camera: frames 1 and 4 are different meshes.
        assert live[1].shape != live[4].shape or np.abs(live[1] - live[4]).max() > 1.0
        bound = bake_plan.sea_vertices(sea_object.params_of(obj), camera_follow.pixel_angle(scene, moving_camera))
        assert max(len(p) for p in live.values()) <= bound  # the estimate's vertex count is a bound
        assert bpy.ops.seawater.bake_sea() == {"FINISHED"}
        path = tmp_path / "horizon.blend"
        bpy.data.libraries.write(str(path), {obj})  # the estimate bounds the bake (+ the file)
        assert path.stat().st_size < bake_plan.bake_bytes(bound, 4, horizon=True) + 2 * 2**20
        baked = _live(scene, obj, (1, 3, 4))
        for f in (1, 3, 4):
            assert np.array_equal(baked[f], live[f])
            scene.frame_set(f)
            assert sea_bake.stale_reason(obj, scene) is None
        # The camera's path edited after the bake: stale where it moved, not where it did not.
        moving_camera.location = (80.0, 15.0, 30.0)
        moving_camera.keyframe_insert("location", frame=4)
        scene.frame_set(4)
        assert "camera" in sea_bake.stale_reason(obj, scene)
        assert np.array_equal(sea_object.evaluated_positions(obj), live[4])  # it still plays the bake
        scene.frame_set(1)
        assert sea_bake.stale_reason(obj, scene) is None
        # Another camera followed: stale at every frame.
        other = bpy.data.objects.new("Other Camera", bpy.data.cameras.new("Other Camera"))
        scene.collection.objects.link(other)
        obj.seawater.camera = other
        assert "another camera" in sea_bake.stale_reason(obj, scene)
        obj.seawater.camera = None
        bpy.data.cameras.remove(other.data)
    finally:
        if sea_bake.is_baked(obj):
            bpy.ops.seawater.free_bake()
        scene.frame_start, scene.frame_end = 1, 250
