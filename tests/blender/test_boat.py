"""The `boat` sample scene (#18 item 4): an open boat rides the moderate sea in an animation, its
pose following height_at (damped as its float says), and no water shows in its cockpit."""

import math
from pathlib import Path

import bpy
import numpy as np
import pytest
from motion import evaluated_vertices, pitch_roll, rigid_motion

from seawater_addon import api
from seawater_addon.blender.batch import scene_build
from seawater_addon.blender.sea import floating
from seawater_addon.core import hull_shape
from seawater_addon.core.scene_file import load_scene

BOAT = Path(__file__).parents[2] / "sample_scenes" / "boat.toml"
FRAMES = (1, 13, 25, 37, 49, 61, 72)


@pytest.fixture(scope="module")
def boat_scene():
    spec = load_scene(BOAT)
    scene = scene_build.build_scene(spec)
    yield spec, scene
    bpy.data.scenes.remove(scene)


def test_the_boat_rides_the_waves_as_height_at_says(boat_scene):
    spec, scene = boat_scene
    b = spec.boat
    boat, sea = scene.objects["boat Boat"], scene.objects["boat Sea"]
    assert floating.sea_of(boat) == sea
    dg = scene.view_layers[0].depsgraph
    mod = floating.float_modifier(boat)
    mod.show_viewport = False
    scene.frame_set(1)
    rest = evaluated_vertices(boat, dg)  # the shell before the float moves it
    mod.show_viewport = True
    fps = scene.render.fps / scene.render.fps_base
    step = 3.0 * b["damping"] / 8.0 * fps  # the float's past instants, frames apart
    w = np.exp(-3.0 * np.arange(8) / 8.0)
    half_l, half_b = b["length"] / 2, b["beam"] / 2
    heading = math.radians(b["heading"])
    c, s = math.cos(heading), math.sin(heading)
    x0, y0 = b["location"]
    points = [
        (c * dx - s * dy + x0, s * dx + c * dy + y0)
        for dx, dy in ((0, half_l), (0, -half_l), (-half_b, 0), (half_b, 0))
    ]
    poses = []
    for frame in FRAMES:
        scene.frame_set(frame)
        r, t = rigid_motion(rest, evaluated_vertices(boat, dg))
        h = [
            float(np.dot(w, [api.height_at(sea, x, y, frame - k * step, scene) for k in range(8)]) / w.sum())
            for x, y in points
        ]
        heave = np.mean(h) - 0.0  # the builder puts the origin at the waterline: draft 0
        pitch, roll = math.atan2(h[0] - h[1], b["length"]), math.atan2(h[2] - h[3], b["beam"])
        got_pitch, got_roll = pitch_roll(r)  # in the object's frame (turned by the heading about Z)
        assert abs(t[2] - heave) < 1e-3, (frame, t[2], heave)
        assert abs(math.degrees(got_pitch - pitch)) < 0.5 and abs(math.degrees(got_roll - roll)) < 0.5, frame
        poses.append((t[2], math.degrees(pitch), math.degrees(roll)))
    heaves, pitches, _ = np.array(poses).T
    assert np.ptp(heaves) > 0.3 and np.ptp(pitches) > 3.0, poses  # it rides a 1.5 m sea


def _inside(points, verts, faces):
    """Which points lie inside the convex closed mesh (verts, faces with outward normals)."""
    inside = np.ones(len(points), bool)
    for f in faces:
        a, b_, c = verts[f[0]], verts[f[1]], verts[f[2]]
        n = np.cross(b_ - a, c - a)
        inside &= (points - a) @ n < 0.0
    return inside


def test_no_water_in_the_cockpit(boat_scene):
    spec, scene = boat_scene
    b = spec.boat
    sea, hull = scene.objects["boat Sea"], scene.objects["boat Dry Hull"]
    assert sea.seawater.hull == hull and floating.sea_of(hull) == sea
    verts, faces = hull_shape.dry_hull(b["length"], b["beam"], b["depth"], b["draft"], scene_build.WALL)
    dg = scene.view_layers[0].depsgraph
    rest = np.array([v.co[:] for v in hull.data.vertices])

    def wet_faces():
        dg.update()
        me = sea.evaluated_get(dg).data
        co = np.empty(len(me.vertices) * 3, np.float32)
        me.vertices.foreach_get("co", co)
        co = co.reshape(-1, 3) @ np.array(sea.matrix_world)[:3, :3].T + np.array(sea.matrix_world)[:3, 3]
        r, t = rigid_motion(rest, evaluated_vertices(hull, dg))  # the float's motion, in the hull's object space
        m = np.array(hull.matrix_world)
        local = ((co - m[:3, 3]) @ m[:3, :3] - t) @ r  # world -> object space -> before the float
        starts = np.empty(len(me.polygons), np.int32)
        me.polygons.foreach_get("loop_start", starts)
        corners = np.empty(len(me.loops), np.int32)
        me.loops.foreach_get("vertex_index", corners)
        inside = _inside(local, verts, faces)
        total = np.add.reduceat(inside[corners].astype(int), starts)
        sizes = np.diff(np.append(starts, len(corners)))
        return int(np.sum(total == sizes))

    for frame in (1, 30, 60):
        scene.frame_set(frame)
        assert wet_faces() == 0, frame
    sea.seawater.hull = None
    try:
        assert wet_faces() > 8  # without the dry hull the sea fills the cockpit (15 cells at 640x360)
    finally:
        sea.seawater.hull = hull
