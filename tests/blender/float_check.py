"""Run in a fresh process without the add-on: open a saved .blend and print the evaluated
vertices of the object called argv[2] at frame argv[3], as one JSON line."""

import json
import sys

import bpy

blend, name, frame = sys.argv[1], sys.argv[2], int(sys.argv[3])
bpy.ops.wm.open_mainfile(filepath=blend)
assert "seawater" not in bpy.types.Object.bl_rna.properties  # the add-on is not loaded
scene = bpy.data.scenes[0]
scene.frame_set(frame)
obj = scene.objects[name]
ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
me = ev.to_mesh()
print("RESULT " + json.dumps({"vertices": [list(v.co) for v in me.vertices]}))
ev.to_mesh_clear()
