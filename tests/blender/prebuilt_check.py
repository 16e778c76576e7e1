"""Run in a fresh process: build a small sea from a scene file and report how its node groups came.

argv[1]: the scene file. Prints one JSON line: whether the built groups' file was there before,
how long the build took, the groups made, any ``.001`` copies, and a digest of the evaluated mesh.
"""

import hashlib
import json
import sys
import time
from pathlib import Path

from seawater_addon.blender.batch import scene_build, session
from seawater_addon.core.scene_file import load_scene
from seawater_addon.node_library import node_groups

session.start()
import bpy  # noqa: E402
import numpy as np  # noqa: E402

path = node_groups.prebuilt.path()
had = path.is_file()
start = time.perf_counter()
scene = scene_build.build_scene(load_scene(Path(sys.argv[1])))
took = time.perf_counter() - start
sea = next(o for o in scene.objects if o.type == "MESH" and o.modifiers)
mesh = sea.evaluated_get(scene.view_layers[0].depsgraph).data
co = np.empty(len(mesh.vertices) * 3, np.float32)
mesh.vertices.foreach_get("co", co)
groups = sorted(g.name for g in bpy.data.node_groups if g.name.startswith("SeaWater"))
result = {
    "had": had,
    "took": took,
    "groups": groups,
    "copies": [g for g in groups if g[-4:-3] == "." and g[-3:].isdigit()],
    "mesh": hashlib.sha256(co.tobytes()).hexdigest(),
    "file": path.is_file(),
}
print("RESULT " + json.dumps(result))
