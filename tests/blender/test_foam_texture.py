"""Foam is textured in the shader: the coverage the sea computes, broken into patches by a
noise that rides on the surface. Rendered in Cycles through the FOAM debug channel."""

import bpy
import numpy as np

from seawater_addon.blender.batch import render_setup, renderer
from seawater_addon.blender.look import images, shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SeaParams


def _foam_scene():
    scene = bpy.data.scenes.new("foam-texture")
    params = SeaParams(
        extent="PATCH",
        size=40.0,
        resolution=160,
        waves=24,
        choppiness=2.5,
        wind_speed=14.0,
        seed=3,
        foam_auto=False,
        foam_threshold=0.9,
        foam_softness=0.5,
    )
    mat = shading.sea_material(params, shading={"normal_map": False}, scene=scene)
    sea = sea_object.create_sea(scene.collection, params, material=mat)
    cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam"))
    cam.data.type, cam.data.ortho_scale = "ORTHO", 30.0
    cam.location = (0.0, 0.0, 30.0)
    scene.collection.objects.link(cam)
    scene.camera = cam
    render_setup.configure(scene, "CYCLES", samples=1, resolution=(48, 48), file_format="EXR", deterministic=True)
    scene.cycles.filter_width = 0.01
    scene.view_settings.view_transform = "Standard"
    return scene, sea, mat


def _render(scene, path):
    renderer.render_still(scene, path)
    return images.read_image(path)[..., 0].astype(np.float64)


def test_foam_is_broken_into_patches_between_one_minus_contrast_and_one(tmp_path):
    scene, sea, mat = _foam_scene()
    shading.set_debug(mat, "FOAM")
    textured = _render(scene, tmp_path / "textured.exr")
    multiply = mat.node_tree.nodes[shading.FOAM_TEXTURE].outputs["Fac"].links[0].to_node.outputs[0].links[0].to_node
    multiply.mute = True  # a muted Math node passes its first input: the untextured coverage
    plain = _render(scene, tmp_path / "plain.exr")
    foamy = plain > 0.3
    assert foamy.mean() > 0.05  # a storm: foam on a good part of the view
    assert np.all(textured <= plain + 1e-4)
    assert np.all(textured >= (1.0 - shading.FOAM_TEXTURE_CONTRAST) * plain - 1e-4)
    ratio = textured[foamy] / plain[foamy]
    assert ratio.std() > 0.1 and ratio.min() < 0.6 and ratio.max() > 0.9  # patches, not a uniform dimming
    bpy.data.objects.remove(sea)
    bpy.data.scenes.remove(scene)
