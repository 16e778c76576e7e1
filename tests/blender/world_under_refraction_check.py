"""Fresh process, no add-on: how much of a white world's light reaches a diffuse floor under a
plane that casts no shadow, for the plane's shader (argv[-2]: refraction, refraction_ior1,
transparent) and a setting (argv[-1]: none, caustics = refractive caustics on, sun = a sun
instead of the world). docs/light-model.md: under a sharp Refraction BSDF Cycles lights the
floor by lamps but not by the world (0.038 against 0.81 under a Transparent BSDF)."""

import sys

import bpy
import numpy as np

kind, mode = sys.argv[-2], sys.argv[-1]
bpy.ops.wm.read_factory_settings(use_empty=True)
sc = bpy.context.scene
sc.render.engine = "CYCLES"
sc.cycles.samples, sc.cycles.device = 64, "CPU"
sc.render.resolution_x = sc.render.resolution_y = 16
sc.cycles.caustics_reflective = False
sc.cycles.caustics_refractive = mode == "caustics"
world = bpy.data.worlds.new("White")
world.use_nodes = True
sc.world = world
background = world.node_tree.nodes["Background"]
background.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
background.inputs["Strength"].default_value = 0.0 if mode == "sun" else 1.0
if mode == "sun":
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
    sun.data.energy = 3.0
    sc.collection.objects.link(sun)
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
sc.collection.objects.link(cam)
cam.location = (0.0, 0.0, 10.0)
sc.camera = cam


def plane(name, z, material):
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([(-20, -20, z), (20, -20, z), (20, 20, z), (-20, 20, z)], [], [(0, 1, 2, 3)])
    mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    sc.collection.objects.link(obj)
    return obj


floor_mat = bpy.data.materials.new("Floor")
floor_mat.use_nodes = True
floor_mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.8, 0.8, 0.8, 1.0)
plane("Floor", -2.5, floor_mat)
water_mat = bpy.data.materials.new("Water")
water_mat.use_nodes = True
nt = water_mat.node_tree
nt.nodes.clear()
bsdf = nt.nodes.new("ShaderNodeBsdfTransparent" if kind == "transparent" else "ShaderNodeBsdfRefraction")
if kind != "transparent":
    bsdf.inputs["IOR"].default_value = 1.0 if kind == "refraction_ior1" else 1.333
    bsdf.inputs["Roughness"].default_value = 0.0
nt.links.new(bsdf.outputs[0], nt.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
plane("Water", 0.0, water_mat).visible_shadow = False
sc.render.image_settings.file_format = "OPEN_EXR"
sc.render.filepath = f"/tmp/world_under_{kind}_{mode}.exr"
bpy.ops.render.render(write_still=True)
px = np.array(bpy.data.images.load(sc.render.filepath).pixels[:]).reshape(16, 16, 4)
print("RESULT", kind, mode, px[4:12, 4:12, :3].reshape(-1, 3).mean(0).round(4).tolist())
