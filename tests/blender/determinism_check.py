"""Fresh process: build a scene from a scene file and print SHA-256 digests of what it produced:
the evaluated sea mesh and its foam, the detail and sphere normal maps, and a tiny Cycles render."""

import hashlib
import json
import sys

import bpy
import numpy as np

from seawater_addon.blender.batch import scene_build, session
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.normalmap import TexGenSphereNormalMap
from seawater_addon.core.scene_file import load_scene


def digest(a):
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


session.start()
spec = load_scene(sys.argv[1])
scene = scene_build.build_scene(spec)
session.make_current(scene)
scene.frame_set(7)
sea = next(o for o in scene.objects if o.seawater.is_sea)
params = sea_object.params_of(sea)
img = shading.detail_image(params, spec.shading)
detail = np.array(img.pixels[:], np.float32)
scene.render.filepath = sys.argv[2]
bpy.ops.render.render(write_still=True, scene=scene.name)
out = {
    "mesh": digest(sea_object.evaluated_positions(sea)),
    "foam": digest(sea_object.evaluated_attribute(sea, "seawater_foam")),
    "detail_map": digest(detail),
    "sphere_map": digest(TexGenSphereNormalMap(10, 0.5).image(256)),
}
print("RESULT " + json.dumps(out))
