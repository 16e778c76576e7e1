# SPDX-License-Identifier: GPL-3.0-or-later
"""A UV sphere shaded with the sphere-disc normal map (the paper's Figures 3 and 4)."""

from __future__ import annotations

import bmesh
import bpy

from ...core.normalmap import TexGenSphereNormalMap
from .. import compat
from . import images
from .node_build import new_node

SEGMENTS, RINGS = 128, 64


def uv_sphere_mesh(name, radius=1.0):
    """Blender's UV sphere (bmesh.ops.create_uvsphere) with its UV map, smooth shaded."""
    me = bpy.data.meshes.new(name)
    bm = bmesh.new()
    try:
        bm.loops.layers.uv.new("UVMap")  # calc_uvs fills the active UV layer
        bmesh.ops.create_uvsphere(bm, u_segments=SEGMENTS, v_segments=RINGS, radius=radius, calc_uvs=True)
        for f in bm.faces:
            f.smooth = True
        bm.to_mesh(me)
    finally:
        bm.free()
    return me


def normal_map_material(name, image, color=(0.8, 0.8, 0.8)):
    """Principled BSDF whose normal comes from ``image`` through a tangent-space Normal Map."""
    mat = compat.new_material(name)
    nt = mat.node_tree
    bsdf = nt.nodes.get("Principled BSDF") or new_node(nt, "ShaderNodeBsdfPrincipled")
    bsdf.inputs["Base Color"].default_value = (*color, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.35
    uv = new_node(nt, "ShaderNodeUVMap")
    uv.uv_map = "UVMap"
    tex = new_node(nt, "ShaderNodeTexImage")
    tex.name = "Normal Map Image"
    tex.image = image
    tex.interpolation = "Closest"  # keep the disc edges crisp, as the texels say
    nmap = new_node(nt, "ShaderNodeNormalMap")
    nmap.name = "Normal Map"
    nmap.space = "TANGENT"
    nmap.uv_map = "UVMap"
    nt.links.new(uv.outputs["UV"], tex.inputs["Vector"])
    nt.links.new(tex.outputs["Color"], nmap.inputs["Color"])
    nt.links.new(nmap.outputs["Normal"], bsdf.inputs["Normal"])
    return mat


def add_sphere(collection, settings, name="Normal Map Sphere", image=None):
    """A sphere shaded with ``image``, or with a map made from ``settings`` (the scene file's)."""
    if image is None:
        gen = TexGenSphereNormalMap(settings["resolution"], settings["bump_radius"])
        image = images.data_image_from_pixels(f"{name} Map", gen.image(settings["size"], settings["size"]))
    me = uv_sphere_mesh(name, settings["radius"])
    me.materials.append(normal_map_material(name, image, settings["color"]))
    obj = bpy.data.objects.new(name, me)
    obj.location = settings["location"]
    collection.objects.link(obj)
    return obj
