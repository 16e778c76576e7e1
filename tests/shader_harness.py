"""Render the sea shader's debug channels in Cycles and decode them (used by the tests)."""

from __future__ import annotations

from pathlib import Path

import bpy
import numpy as np
from mathutils import Vector

from seawater_addon.blender import compat
from seawater_addon.blender.batch import render_setup, renderer
from seawater_addon.blender.look import images, shading
from seawater_addon.node_library import node_groups

DEBUG = node_groups.surface.DEBUG
VECTOR_CHANNELS = node_groups.surface.VECTOR_CHANNELS


def debug_scene(sun_dir=(0.3, -0.4, 0.866), roughness=0.3, ior=1.333, size=48, irradiance=2.0):
    """A smooth sphere under a sun, seen by a camera: a wide range of N, V and L."""
    scene = bpy.data.scenes.new("shader-debug")
    cam = bpy.data.objects.new("cam", bpy.data.cameras.new("cam"))
    cam.location = (0.0, -6.0, 2.0)
    cam.rotation_euler = (Vector((0, 0, 0)) - cam.location).to_track_quat("-Z", "Y").to_euler()
    scene.collection.objects.link(cam)
    scene.camera = cam
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    L = Vector(sun_dir).normalized()
    sun.rotation_euler = L.to_track_quat("Z", "Y").to_euler()
    sun.data.energy = irradiance
    scene.collection.objects.link(sun)
    from seawater_addon.blender.look.sphere import uv_sphere_mesh

    me = uv_sphere_mesh("ball", 1.6)
    mat = shading.sea_material(shading={"roughness": roughness, "ior": ior, "normal_map": False}, sun=sun, scene=scene)
    # The light model alone: the detail map's slopes (off here) would widen the highlight.
    shading.surface_node(mat).inputs["Detail Slope Variance"].default_value = 0.0
    me.materials.append(mat)
    ball = bpy.data.objects.new("ball", me)
    scene.collection.objects.link(ball)
    world = compat.new_world("black")
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    scene.world = world
    render_setup.configure(scene, "CYCLES", samples=1, resolution=(size, size), file_format="EXR", deterministic=True)
    scene.cycles.filter_width = 0.01  # one sample at the pixel centre, no blending
    scene.view_settings.view_transform = "Standard"
    return scene, mat, np.array(L)


def render_channel(scene, mat, name, folder: Path):
    shading.set_debug(mat, name)
    path = folder / f"{name}.exr"
    renderer.render_still(scene, path)
    px = images.read_image(path)[..., :3].astype(np.float64)
    if name in VECTOR_CHANNELS:
        return px * 2.0 - 1.0
    return px[..., 0]
