"""Fresh process: save a float as a file of the previous version would hold it (a float group
of version 2 whose "Sea" input is the sea itself, no Waves object, a wave table without the
sea's own columns), reopen it with the add-on registered, and report whether it floats as before."""

import json
import sys

import bpy
import numpy as np

from seawater_addon.blender import compat
from seawater_addon.blender.batch import session
from seawater_addon.blender.sea import floating, sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.node_library import node_groups

path = sys.argv[1]
session.start()
scene = bpy.context.scene
sea = sea_object.create_sea(
    scene.collection, SeaParams(extent="PATCH", size=40.0, resolution=32, choppiness=0.7, waves=8, seed=4)
)
me = bpy.data.meshes.new("hull")
corners = [(x, y, z) for x in (-0.5, 0.5) for y in (-0.5, 0.5) for z in (-0.5, 0.5)]
me.from_pydata(corners, [], [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)])
hull = bpy.data.objects.new("hull", me)
scene.collection.objects.link(hull)
hull.location = (2.0, 1.0, 0.0)
mod = floating.add_float(hull, sea, length=3.0, beam=1.2, draft=0.2)
scene.frame_set(30)


def vertices():
    ev = hull.evaluated_get(bpy.context.evaluated_depsgraph_get())
    return np.array([v.co[:] for v in ev.data.vertices])


want = vertices()
tree = mod.node_group
old = tree.interface.new_socket("Sea", in_out="INPUT", socket_type="NodeSocketObject")
tree.interface.remove(next(i for i in tree.interface.items_tree if getattr(i, "name", "") == "Waves"))
compat.set_modifier_input(mod, old.identifier, sea)
tree[node_groups.groups.VERSION_KEY] = 2
bpy.data.objects.remove(sea.seawater.waves_object)
for name in node_groups.floating.SEA_COLUMNS:
    sea.data.attributes.remove(sea.data.attributes[name])
bpy.ops.wm.save_as_mainfile(filepath=path)
bpy.ops.wm.open_mainfile(filepath=path)  # load_post migrates
hull, scene = bpy.data.objects["hull"], bpy.context.scene
scene.frame_set(30)
got = vertices()
print(
    "RESULT "
    + json.dumps(
        {
            "version": bpy.data.node_groups[node_groups.floating.NAME].get(node_groups.groups.VERSION_KEY),
            "sea": getattr(floating.sea_of(hull), "name", None),
            "moved": float(np.abs(want - np.array([v.co[:] for v in hull.data.vertices])).max()),
            "max_error": float(np.abs(got - want).max()),
        }
    )
)
