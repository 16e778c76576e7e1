"""Fresh process: run each operator as the UI does (with an undo step), undo, compare the scene with
the state before, redo, compare with the state after. Prints one RESULT line of JSON.

Undo reloads data-blocks, so everything is looked up again by name after each step. Blender 5.2's
undo now and then brings a sea material back without its surface group (derive.on_undo): the
step is then redone and undone again, as the panel tells the artist, and counted.
"""

import json

import bpy
import numpy as np

from seawater_addon.blender.batch import session
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SEA_SPECS

COLLECTIONS = ("objects", "meshes", "materials", "node_groups", "images", "scenes", "worlds", "lights")


def fingerprint():
    scene = bpy.context.scene
    fp = {k: sorted(i.name for i in getattr(bpy.data, k)) for k in COLLECTIONS}
    fp["render"] = [
        scene.render.engine,
        scene.eevee.taa_render_samples,
        scene.cycles.samples,
        scene.eevee.use_shadows,
        scene.cycles.max_bounces,
        scene.cycles.caustics_refractive,
    ]
    for obj in bpy.data.objects:
        if obj.seawater.is_sea:
            fp[obj.name] = {s.name: _plain(getattr(obj.seawater, s.name)) for s in SEA_SPECS}
            fp[obj.name + " mesh"] = round(float(np.abs(sea_object.evaluated_positions(obj)).sum()), 3)
            node = shading.surface_node(obj.active_material)
            fp[obj.name + " shading"] = {
                i.name: _plain(i.default_value) for i in node.inputs if hasattr(i, "default_value")
            }
    return fp


def lost_surfaces():
    """The seas whose material lost its surface group, each with the error its panel shows."""
    return [
        (o.name, o.seawater.error)
        for o in bpy.data.objects
        if o.seawater.is_sea and shading.surface_lost(o.active_material)
    ]


def _plain(v):
    return (
        [round(float(x), 5) for x in v]
        if hasattr(v, "__len__") and not isinstance(v, str)
        else (round(v, 5) if isinstance(v, float) else v)
    )


def select_sea():
    sea = bpy.data.objects["Sea"]
    bpy.context.view_layer.objects.active = sea
    sea.select_set(True)
    return sea


def set_wind():
    select_sea().seawater.wind_speed = 17.0


def edit_without_updates():
    """A script's batch edit: settings change, the waves wait for seawater.update_sea."""
    s = select_sea().seawater
    s.suspend_updates = True
    s.seed = 99
    s.suspend_updates = False
    bpy.ops.ed.undo_push(message="edit seed")


STEPS = [  # (label, action): what an artist does from the panel, in order
    (
        "seawater.add_sea",
        lambda: bpy.ops.seawater.add_sea("EXEC_DEFAULT", True, extent="PATCH", resolution=16, waves=4),
    ),
    ("edit wind speed", set_wind),
    ("seawater.update_sea", lambda: bpy.ops.seawater.update_sea("EXEC_DEFAULT", True)),
    (
        "seawater.apply_preset storm",
        lambda: (select_sea(), bpy.ops.seawater.apply_preset("EXEC_DEFAULT", True, name="storm")),
    ),
    (
        "seawater.apply_preset tropical_shallows",
        lambda: (select_sea(), bpy.ops.seawater.apply_preset("EXEC_DEFAULT", True, name="tropical_shallows")),
    ),
    (
        "seawater.setup_render CYCLES",
        lambda: bpy.ops.seawater.setup_render("EXEC_DEFAULT", True, engine="CYCLES", samples=8),
    ),
    ("seawater.setup_render EEVEE", lambda: bpy.ops.seawater.setup_render("EXEC_DEFAULT", True, engine="EEVEE")),
    ("seawater.generate_normal_map", lambda: bpy.ops.seawater.generate_normal_map("EXEC_DEFAULT", True)),
    ("seawater.add_normal_map_sphere", lambda: bpy.ops.seawater.add_normal_map_sphere("EXEC_DEFAULT", True)),
]

session.start()
bpy.context.scene.seawater.normal_map_size = 64
bpy.ops.ed.undo_push(message="start")
results = []
for label, action in STEPS:
    if label == "seawater.update_sea":
        edit_without_updates()
    before = fingerprint()
    action()
    if label == "edit wind speed":  # a property edit in the panel pushes its own step
        bpy.ops.ed.undo_push(message=label)
    after = fingerprint()
    bpy.ops.ed.undo()
    undone = fingerprint()
    lost = lost_surfaces()
    if lost:  # Blender's rare undo glitch: the artist's way back, then the comparison as usual
        bpy.ops.ed.redo()
        bpy.ops.ed.undo()
        undone = fingerprint()
    bpy.ops.ed.redo()
    redone = fingerprint()
    diff = sorted(k for k in set(before) | set(undone) if before.get(k) != undone.get(k))
    rediff = sorted(k for k in set(after) | set(redone) if after.get(k) != redone.get(k))
    results.append(
        {
            "step": label,
            "changed": before != after,
            "undo_diff": diff,
            "redo_diff": rediff,
            "lost": lost,
            "lost_after_retry": lost_surfaces(),
        }
    )
print("RESULT " + json.dumps(results))
