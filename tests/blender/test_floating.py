"""Objects in the sea (#18): Float on Sea moves a hull with the surface that renders."""

import math

import bmesh
import bpy
import numpy as np
import pytest
from check_scripts import run_check
from motion import evaluated_vertices, pitch_roll, rigid_motion

from seawater_addon import api
from seawater_addon.blender.batch import session
from seawater_addon.blender.sea import camera_follow, floating, sea_object
from seawater_addon.core.params import ParameterError, SeaParams
from seawater_addon.node_library import node_groups

LENGTH, BEAM = 4.0, 1.5


def box(scene, location):
    me = bpy.data.meshes.new("hull")
    bm = bmesh.new()
    bmesh.ops.create_cube(bm, size=1.0)
    bmesh.ops.scale(bm, vec=(BEAM, LENGTH, 1.0), verts=bm.verts)
    bm.to_mesh(me)
    bm.free()
    obj = bpy.data.objects.new("hull", me)
    scene.collection.objects.link(obj)
    obj.location = location
    return obj


def test_a_hull_heaves_pitches_and_rolls_with_height_at(scene, reliability):
    # a fine grid (15 cm) over waves of 8 m and more: the mesh the rays hit is the analytic surface
    sea = sea_object.create_sea(
        scene.collection,
        SeaParams(extent="PATCH", size=60.0, resolution=400, min_wavelength=8.0, choppiness=0.8, waves=24, seed=3),
    )
    x0, y0 = 3.0, -2.0
    hull = box(scene, (x0, y0, 0.0))
    for o in scene.objects:
        o.select_set(o in (hull, sea))
    bpy.context.view_layer.objects.active = sea
    assert bpy.ops.seawater.add_float() == {"FINISHED"}
    mod = floating.float_modifier(hull)
    assert mod is not None and mod.node_group.name == node_groups.floating.NAME
    draft = 0.2  # a fifth of the 1 m box's height
    rest = np.array([v.co[:] for v in hull.data.vertices])
    seen = []
    for frame in (1, 20, 40, 75):
        scene.frame_set(frame)
        r, t = rigid_motion(rest, evaluated_vertices(hull))
        h = {
            k: float(api.height_at(sea, x0 + dx, y0 + dy, frame))
            for k, (dx, dy) in {
                "bow": (0, LENGTH / 2),
                "stern": (0, -LENGTH / 2),
                "port": (-BEAM / 2, 0),
                "stb": (BEAM / 2, 0),
            }.items()
        }
        heave = sum(h.values()) / 4 - draft
        pitch, roll = math.atan2(h["bow"] - h["stern"], LENGTH), math.atan2(h["port"] - h["stb"], BEAM)
        got_pitch, got_roll = pitch_roll(r)  # Euler XYZ: pitch about X, then roll about Y
        # The float evaluates the same height field as height_at (in float32): 1e-4 m, and the
        # angles that 1e-4 m over the hull's length and beam allow.
        assert abs(t[2] - heave) < 1e-4, (frame, t[2], heave)
        assert abs(math.degrees(got_pitch - pitch)) < 0.01 and abs(math.degrees(got_roll - roll)) < 0.01, frame
        seen.append((heave, math.degrees(pitch), math.degrees(roll)))
    heaves, pitches, rolls = np.array(seen).T
    assert np.ptp(heaves) > 0.3 and np.ptp(pitches) > 2.0 and np.ptp(rolls) > 2.0  # it really rides waves
    reliability("floating hulls checked against height_at (heave, pitch, roll)", len(seen))


def test_a_hull_rides_a_horizon_sea(scene):
    # The float evaluates the height field, not the horizon sea's coarser mesh: it agrees with
    # height_at as on a patch (rays at the mesh were 2-15 mm off 7 m from this camera).
    # The sea's detail follows the camera: the test's own, where the startup scene has one.
    cam = bpy.data.objects.new("float camera", bpy.data.cameras.new("float camera"))
    scene.collection.objects.link(cam)
    cam.location = (7.36, -6.93, 4.96)
    cam.rotation_euler = (math.radians(63.6), 0.0, math.radians(46.7))
    r = scene.render  # and the render size the sea's triangles are sized for (pixels)
    before = scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage
    scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = cam, 1920, 1080, 100
    try:
        _ride_horizon(scene)
    finally:
        scene.camera, r.resolution_x, r.resolution_y, r.resolution_percentage = before


def _ride_horizon(scene):
    sea = sea_object.create_sea(scene.collection, SeaParams(min_wavelength=8.0, choppiness=0.8, waves=24, seed=3))
    camera_follow.update_inputs(sea, scene)
    x0, y0 = 3.0, -2.0
    hull = box(scene, (x0, y0, 0.0))
    floating.add_float(hull, sea)
    rest = np.array([v.co[:] for v in hull.data.vertices])
    got, want = [], []
    for frame in (1, 20, 40, 75):
        scene.frame_set(frame)
        got.append(rigid_motion(rest, evaluated_vertices(hull))[1][2])
        hull_points = [(0, LENGTH / 2), (0, -LENGTH / 2), (-BEAM / 2, 0), (BEAM / 2, 0)]
        want.append(np.mean([api.height_at(sea, x0 + dx, y0 + dy, frame) for dx, dy in hull_points]) - 0.2)
    assert np.ptp(want) > 0.3 and np.max(np.abs(np.subtract(got, want))) < 1e-4, (got, want)


def test_a_saved_file_floats_the_hull_without_the_addon(scene, tmp_path):
    sea = sea_object.create_sea(
        scene.collection, SeaParams(extent="PATCH", size=40.0, resolution=64, choppiness=0.8, waves=12, seed=8)
    )
    hull = box(scene, (1.0, 2.0, 0.0))
    floating.add_float(hull, sea)
    scene.frame_set(30)
    here = evaluated_vertices(hull)
    assert np.abs(here - np.array([v.co[:] for v in hull.data.vertices])).max() > 0.05  # it moved
    blend = tmp_path / "float.blend"
    session.save_blend(scene, blend)
    there = np.array(run_check("float_check.py", blend, hull.name, 30)["vertices"])
    assert np.abs(there - here).max() < 1e-6


def test_float_on_sea_needs_a_sea_and_something_to_float(scene):
    hull = box(scene, (0.0, 0.0, 0.0))
    for o in scene.objects:
        o.select_set(o == hull)
    bpy.context.view_layer.objects.active = hull
    assert not bpy.ops.seawater.add_float.poll()
    with pytest.raises(ParameterError, match="sea: expected a sea object"):
        floating.add_float(hull, hull)


def test_damping_low_passes_the_motion_over_past_instants(scene):
    # A sea moved and turned (the float works in the sea's own space) and a float with 1.5 s of
    # damping: its heave is the exponentially weighted mean of height_at over 8 past instants
    # (node_groups.floating: w_k = exp(-3k/8), instants 3 * 1.5 s / 8 apart), less the draft.
    sea = sea_object.create_sea(
        scene.collection,
        SeaParams(extent="PATCH", size=80.0, resolution=64, choppiness=0.6, waves=16, seed=5, time_scale=1.3),
    )
    sea.location = (5.0, -3.0, 0.4)
    sea.rotation_euler = (0.0, 0.0, math.radians(30.0))
    x0, y0, damping, draft = -4.0, 6.0, 1.5, 0.25
    hull = box(scene, (x0, y0, 0.0))
    floating.add_float(hull, sea, draft=draft, damping=damping)
    still = box(scene, (x0, y0, 0.0))
    floating.add_float(still, sea, draft=draft)
    rest = np.array([v.co[:] for v in hull.data.vertices])
    fps = scene.render.fps / scene.render.fps_base
    step = 3.0 * damping / 8.0 * fps  # frames between the instants
    w = np.exp(-3.0 * np.arange(8) / 8.0)
    hull_points = [(0, LENGTH / 2), (0, -LENGTH / 2), (-BEAM / 2, 0), (BEAM / 2, 0)]
    damped, undamped = [], []
    for frame in range(30, 130, 10):
        scene.frame_set(frame)
        got = rigid_motion(rest, evaluated_vertices(hull))[1][2]
        past = [
            np.mean([api.height_at(sea, x0 + dx, y0 + dy, frame - k * step) for dx, dy in hull_points])
            for k in range(8)
        ]
        want = float(np.dot(w, past) / w.sum()) - draft
        assert abs(got - want) < 1e-4, (frame, got, want)
        damped.append(got)
        undamped.append(rigid_motion(rest, evaluated_vertices(still))[1][2])
    # a low-pass: the damped hull heaves less than the one that rides the surface as it is
    assert np.std(damped) < 0.8 * np.std(undamped), (np.std(damped), np.std(undamped))


def test_a_float_saved_by_the_previous_version_floats_the_same_after_loading(tmp_path):
    res = run_check("old_float_check.py", tmp_path / "old_float.blend")
    assert res["version"] == node_groups.floating.VERSION and res["sea"] == "Sea"
    assert res["moved"] > 0.05 and res["max_error"] < 1e-6, res
