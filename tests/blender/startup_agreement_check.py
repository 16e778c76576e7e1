"""Fresh process, Blender's own startup scene (cube, point light, camera, grey world): a default
*Add Sea*, then the panel's *EEVEE Preview* and *Cycles Check* at 320x180; prints the agreement of
the two renders (core.agreement) and where the sea put the cube. argv: output folder."""

import json
import sys
from pathlib import Path

import bpy

from seawater_addon.blender.batch import renderer, session
from seawater_addon.blender.look import images
from seawater_addon.core import agreement

session.start()
out = Path(sys.argv[1])
assert {o.name for o in bpy.data.objects} == {"Cube", "Light", "Camera"}, "not Blender's startup scene"
assert bpy.ops.seawater.add_sea() == {"FINISHED"}
scene = bpy.context.scene
sea = bpy.context.active_object
px = {}
# 320x180, not the sample scenes' 160x90: EEVEE's screen-trace steps are pixels, and at 160 pixels
# across the few it takes from the sea to the cube's foot (render_setup: precision 0) miss the
# waterline's reflection (3.0 % of blocks apart; 0.7 % here, and 1.6 % / 0.6 % at precision 1).
for engine, samples in (("EEVEE", 8), ("CYCLES", 32)):
    assert bpy.ops.seawater.setup_render(engine=engine, samples=samples) == {"FINISHED"}
    scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 320, 180, 100
    scene.cycles.seed = 0  # the panel leaves the seed to the artist; a test needs the same bits
    path = out / f"{engine}.png"
    renderer.render_still(scene, path)
    px[engine] = images.read_image(path)
measured = agreement.agreement(px["EEVEE"], px["CYCLES"])
in_water = sea.seawater.in_water
result = {
    "mean": measured.mean_abs,
    "blocks": measured.block_share,
    "within": measured.within,
    "text": str(measured),
    "in_water": sorted(o.name for o in in_water.objects) if in_water is not None else None,
    "std": [float(px["EEVEE"].std()), float(px["CYCLES"].std())],
}
print("RESULT " + json.dumps(result))
