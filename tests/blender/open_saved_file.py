"""Fresh process with the add-on registered: open a saved .blend (its load handler migrates the
add-on's node groups), render its first frame with Cycles and print one JSON line of findings."""

import json
import sys

import bpy

from seawater_addon.blender.batch import session
from seawater_addon.node_library import node_groups

blend, out = sys.argv[1], sys.argv[2]
session.start()
bpy.ops.wm.open_mainfile(filepath=blend)
scene = bpy.data.scenes[0]
scene.frame_set(scene.frame_start)
bpy.ops.render.render(scene=scene.name)
bpy.data.images["Render Result"].save_render(out, scene=scene)
groups = (node_groups.sea.NAME, node_groups.surface.NAME)
found = {n: bpy.data.node_groups[n].get(node_groups.groups.VERSION_KEY) for n in groups}
print("RESULT " + json.dumps({"versions": found, "saved_by": list(bpy.data.version), "rendered": out}))
