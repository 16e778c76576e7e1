# SPDX-License-Identifier: GPL-3.0-or-later
"""A sea floor's material: its albedo lit through the water (the "SeaWater Floor" group).

The group's water follows the sea through drivers (the sea material's IOR and absorption, the
sea object's height as the water level) and its sun the linked sun (its +Z axis), so an edit
of either reaches the floor without Python, in renders and saved files without the add-on.
"""

from __future__ import annotations

from typing import Any

from ...node_library import node_groups
from .. import compat
from . import shading
from .node_build import new_node

GROUP_NODE = "SeaWater Floor"


def floor_node(material):
    return material.node_tree.nodes.get(GROUP_NODE) if material and material.node_tree else None


def floor_material(name, albedo, sea=None):
    """A rough diffuse floor whose colour is ``albedo`` lit through ``sea``'s water."""
    mat = compat.new_material(name)
    nt = mat.node_tree
    bsdf: Any = nt.nodes["Principled BSDF"]  # Any: its sockets are typed as the base class
    bsdf.inputs["Roughness"].default_value = 0.9
    group = new_node(nt, "ShaderNodeGroup")
    group.node_tree = node_groups.floor.ensure()
    group.name = group.label = GROUP_NODE
    group.location = (-300, 200)
    group.inputs["Albedo"].default_value = (*albedo, 1.0)
    geometry = new_node(nt, "ShaderNodeNewGeometry")
    geometry.location = (-500, 200)
    nt.links.new(geometry.outputs["Position"], group.inputs["Position"])
    nt.links.new(group.outputs["Color"], bsdf.inputs["Base Color"])
    if sea is not None:
        follow_sea(mat, sea)
    return mat


def follow_sea(material, sea):
    """Drive the floor's water (IOR, absorption, level) from the sea object ``sea``."""
    node = floor_node(material)
    water = sea.active_material
    if shading.surface_node(water) is not None:
        path = f'node_tree.nodes["{shading.GROUP_NODE}"].inputs["{{}}"].default_value'
        shading.prop_driver(node.inputs["IOR"], None, water, path.format("IOR"), id_type="MATERIAL")
        for i in range(3):
            absorption = path.format("Absorption") + f"[{i}]"
            shading.prop_driver(node.inputs["Absorption"], i, water, absorption, id_type="MATERIAL")
    _transform_driver(node.inputs["Water Level"], None, sea, "LOC_Z")


def follow_sun(material, sun):
    """The floor's sun: ``sun``'s direction, or none (straight down) when ``sun`` is None."""
    socket = floor_node(material).inputs["Sun Direction"]
    socket.driver_remove("default_value")
    socket.default_value = (0.0, 0.0, 1.0)
    if sun is not None:
        shading.drive_sun_direction(socket, sun)


def _transform_driver(socket, index, obj, channel):
    fc = socket.driver_add("default_value", index) if index is not None else socket.driver_add("default_value")
    fc.driver.type = "AVERAGE"
    var = fc.driver.variables.new()
    var.type = "TRANSFORMS"
    var.targets[0].id = obj
    var.targets[0].transform_type = channel
    var.targets[0].transform_space = "WORLD_SPACE"


def show_floor(sea, floor_obj):
    """Let ``sea``'s material show the flat floor ``floor_obj`` in EEVEE where its refracted view
    ray meets it (Floor Plane): the floor's albedo and caustics there, lit through the water by
    the surface group, without screen-space rays that leave the frame. Cycles keeps tracing rays.

    The floor's height follows through drivers; its albedo is copied (a driver reading the floor's
    material would close a dependency cycle: the floor's water is driven from this material)."""
    water, ground = sea.active_material, floor_obj.active_material
    surface, ground_node = shading.surface_node(water), floor_node(ground)
    if surface is None or ground_node is None:
        return
    nt = water.node_tree
    hit = new_node(nt, "ShaderNodeGroup")
    hit.node_tree = node_groups.floor.ensure_hit()
    hit.name = hit.label = node_groups.floor.HIT_NAME
    hit.location = (-100, -700)
    _transform_driver(hit.inputs["Floor Level"], None, floor_obj, "LOC_Z")
    albedo = new_node(nt, "ShaderNodeRGB")
    albedo.name = albedo.label = "Floor Albedo"
    albedo.outputs["Color"].default_value = tuple(ground_node.inputs["Albedo"].default_value)
    albedo.location = (150, -650)
    color = albedo.outputs["Color"]
    caustics = ground.node_tree.nodes.get("Caustics")
    if caustics is not None:  # the same image at the same place: floor point - floor origin
        local = new_node(nt, "ShaderNodeVectorMath")
        local.operation = "SUBTRACT"
        local.location = (50, -900)
        nt.links.new(hit.outputs["Position"], local.inputs[0])
        for axis, channel in enumerate(("LOC_X", "LOC_Y", "LOC_Z")):
            _transform_driver(local.inputs[1], axis, floor_obj, channel)
        ground_mapping = caustics.inputs["Vector"].links[0].from_node
        mapping = new_node(nt, "ShaderNodeMapping")
        mapping.location = (150, -900)
        for name in ("Location", "Scale"):
            mapping.inputs[name].default_value = ground_mapping.inputs[name].default_value
        tex = new_node(nt, "ShaderNodeTexImage")
        tex.name = "Floor Caustics"
        tex.image, tex.extension = caustics.image, caustics.extension
        tex.location = (300, -900)
        nt.links.new(local.outputs["Vector"], mapping.inputs["Vector"])
        nt.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
        lit = new_node(nt, "ShaderNodeVectorMath")
        lit.operation = "MULTIPLY"
        lit.location = (450, -700)
        nt.links.new(color, lit.inputs[0])
        nt.links.new(tex.outputs["Color"], lit.inputs[1])
        color = lit.outputs["Vector"]
    nt.links.new(color, surface.inputs["Floor Color"])
    surface.inputs["Floor Plane"].default_value = 1.0
