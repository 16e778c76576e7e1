"""Foam is lit as a Lambertian reflector in both engines (node_groups/surface.py).

Ocean optics treats whitecaps as Lambertian (Koepke 1984, Appl. Opt. 23, 1816; Gordon and Wang
1994, Appl. Opt. 33, 7754). A flat sea wholly covered in foam, under a sun 30 degrees up and a
black sky, seen looking towards the sun (where a rough, Oren-Nayar lobe differs most from
Lambert's), then has the radiance rho E cos(60 deg) / pi: hand-derived, rho the foam colour and E
the sun's irradiance (times its colour). Before, the foam was a Diffuse BSDF of roughness 1:
Oren-Nayar in Cycles, Lambert in EEVEE; the default scene's foam near the camera added 0.34-0.55
of EEVEE's light in Cycles (red to blue).
"""

import math

import numpy as np
import pytest

from seawater_addon.blender.batch import render_setup, renderer, scene_build
from seawater_addon.blender.look import images, shading
from seawater_addon.core.scene_file import parse_scene

pytestmark = pytest.mark.render

ELEVATION, IRRADIANCE = 30.0, 3.0
SCENE = {
    # Looking along +Y, 11 degrees down; the sun ahead of the camera (its azimuth is from +X).
    "camera": {"location": [0.0, -10.0, 2.0], "look_at": [0.0, 0.0, 0.0], "lens": 50.0, "clip_end": 1000.0},
    "sun": {"elevation": ELEVATION, "azimuth": 90.0, "strength": IRRADIANCE},
    "sky": {"type": "COLOR", "color": [0.0, 0.0, 0.0], "strength": 0.0},
    "sea": {"extent": "PATCH", "size": 200.0, "resolution": 8, "waves": 1, "wind_speed": 0.0},
    "shading": {"reflection": False, "refraction": False, "specular": False, "normal_map": False},
}


@pytest.mark.parametrize("engine", ["EEVEE", "CYCLES"])
def test_foam_is_lambertian(engine, tmp_path):
    import bpy

    before = bpy.context.scene
    scene = scene_build.build_scene(parse_scene(SCENE))
    try:
        render_setup.configure(scene, engine, samples=16, resolution=(16, 16), deterministic=True, file_format="EXR")
        sea = next(o for o in scene.objects if o.seawater.is_sea)
        nt = sea.active_material.node_tree
        group = shading.surface_node(sea.active_material)
        for link in list(group.inputs["Foam Amount"].links):  # all foam, wherever the waves are
            nt.links.remove(link)
        group.inputs["Foam Amount"].default_value = 1.0
        scene.view_settings.view_transform = "Standard"
        path = tmp_path / f"{engine}.exr"
        renderer.render_still(scene, path)
        seen = images.read_image(path)[8:, :, :3].mean(axis=(0, 1))  # the lower half: all sea
        rho = np.array(group.inputs["Foam Color"].default_value[:3])
        sun = next(o for o in scene.objects if o.type == "LIGHT")
        colour = np.array(sun.data.color)  # the scene file's sun: reddened by the air at 30 degrees
    finally:
        bpy.data.scenes.remove(scene)
    assert bpy.context.scene == before
    expected = rho * colour * IRRADIANCE * math.cos(math.radians(90.0 - ELEVATION)) / math.pi
    assert seen == pytest.approx(expected, rel=0.03)
