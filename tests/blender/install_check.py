"""Run in a fresh process: install the built zip into an isolated user folder and check it.

BLENDER_USER_RESOURCES must point at a temporary folder before bpy is imported, so this runs
as its own interpreter (see test_extension_install.py). Prints one JSON line of findings.
"""

import json
import os
import sys

# The installed extension keeps its built node groups in its own user folder (node_groups/prebuilt.py).
os.environ.pop("SEAWATER_NODE_CACHE", None)

import bpy

zip_path = sys.argv[1]  # argv[2]: where the check render goes
out = {}


def _pointer(cls):
    prop = cls.bl_rna.properties.get("seawater")
    return prop.fixed_type.identifier if prop is not None else None


def snapshot():
    return {
        "operators": sorted(n for n in dir(bpy.ops.seawater) if not n.startswith("_")),
        "classes": sorted(c for c in dir(bpy.types) if c.startswith("SEAWATER_")),
        "object_prop": _pointer(bpy.types.Object),
        "scene_prop": _pointer(bpy.types.Scene),
        "handlers": sum(
            len(h)
            for h in (
                bpy.app.handlers.frame_change_post,
                bpy.app.handlers.load_post,
                bpy.app.handlers.depsgraph_update_post,
                bpy.app.handlers.save_pre,
            )
        ),
        "timers": bpy.app.timers.is_registered,
    }


out["baseline"] = snapshot()
out["baseline"].pop("timers")
bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
import addon_utils  # noqa: E402

module = "bl_ext.user_default.seawater"
out["enabled"] = addon_utils.check(module)[1]
out["installed"] = snapshot()
out["installed"].pop("timers")
# The installed copy builds its node groups from its own node_groups package.
bpy.ops.seawater.add_sea(extent="PATCH", resolution=16, waves=4)
out["node_groups"] = sorted(g.name for g in bpy.data.node_groups if g.name.startswith("SeaWater"))
out["node_groups_module"] = sys.modules[module + ".seawater_addon.node_library"].node_groups.__name__
kept = bpy.utils.extension_path_user(module, path="node-groups")
out["node_groups_kept"] = sorted(os.listdir(kept)) if os.path.isdir(kept) else []
out["sea_vertices"] = len(bpy.context.active_object.evaluated_get(bpy.context.evaluated_depsgraph_get()).data.vertices)
# ... and renders: the panel's Cycles Check, a camera looking down at the sea, a tiny image.
scene = bpy.context.scene
bpy.ops.seawater.setup_render(engine="CYCLES", samples=2)
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 24, 16, 100
cam = bpy.data.objects.new("Check Camera", bpy.data.cameras.new("Check Camera"))
cam.location = (0.0, 0.0, 60.0)
scene.collection.objects.link(cam)
scene.camera = cam
bpy.ops.render.render()
bpy.data.images["Render Result"].save_render(sys.argv[2])
pixels = bpy.data.images.load(sys.argv[2]).pixels[:]
out["render_mean"] = sum(pixels) / len(pixels)
addon_utils.disable(module)
out["disabled"] = snapshot()
out["disabled"].pop("timers")
addon_utils.enable(module)
out["reenabled"] = snapshot()
out["reenabled"].pop("timers")
print("RESULT " + json.dumps(out))
