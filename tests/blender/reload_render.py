"""Run in a fresh process without the add-on: open a saved .blend and render it with Cycles."""

import json
import sys

import bpy

blend, out = sys.argv[1], sys.argv[2]
frame = int(sys.argv[3]) if len(sys.argv) > 3 else None
bpy.ops.wm.open_mainfile(filepath=blend)
assert "seawater" not in bpy.types.Object.bl_rna.properties  # the add-on is not loaded
scene = bpy.data.scenes[0]
bpy.context.window_manager  # noqa: B018
scene.frame_set(scene.frame_start if frame is None else frame)
bpy.ops.render.render(scene=scene.name)
bpy.data.images["Render Result"].save_render(out, scene=scene)
print("RESULT " + json.dumps({"rendered": out}))
