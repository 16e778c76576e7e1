"""Fresh process: save a sea whose node groups look like an older version, reopen it with the
add-on registered, and report whether the groups were rebuilt and the sea evaluates."""

import json
import sys

import bpy
import numpy as np

from seawater_addon.blender.batch import session
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.node_library import node_groups

path = sys.argv[1]
session.start()
scene = bpy.context.scene
obj = sea_object.create_sea(
    scene.collection, SeaParams(extent="PATCH", resolution=16, waves=4), material=shading.sea_material()
)
want = sea_object.evaluated_positions(obj).tolist()
obj_name = obj.name
for name in (node_groups.sea.NAME, node_groups.surface.NAME):
    g = bpy.data.node_groups[name]
    g[node_groups.groups.VERSION_KEY] = 0  # "saved by an earlier version"
    g.nodes.remove(next(n for n in g.nodes if n.bl_idname == "NodeGroupOutput"))  # and broken
bpy.ops.wm.save_as_mainfile(filepath=path)
bpy.ops.wm.open_mainfile(filepath=path)  # load_post migrates
obj = bpy.data.objects[obj_name]
out = {
    "versions": [
        bpy.data.node_groups[n].get(node_groups.groups.VERSION_KEY)
        for n in (node_groups.sea.NAME, node_groups.surface.NAME)
    ],
    "groups": sorted(g.name for g in bpy.data.node_groups if g.name.startswith("SeaWater")),
    "max_error": float(np.max(np.abs(np.array(sea_object.evaluated_positions(obj)) - np.array(want)))),
    "material_uses_group": shading.surface_node(obj.active_material).node_tree.name,
    "cull_behind": obj.seawater.cull_behind,
    "cull_sides": obj.seawater.cull_sides,
}
print("RESULT " + json.dumps(out))
