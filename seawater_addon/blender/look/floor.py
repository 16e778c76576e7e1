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
# The floor material's caustics (sea/caustics_floor.attach): its first texture, taps and blend
FLOOR_CAUSTICS, FLOOR_TAPS, FLOOR_BLEND = "Caustics", "Caustics Taps", "Caustics Bilinear"
# A sea material's lookup of the floor's caustics (show_floor)
CAUSTICS, CAUSTICS_TAPS, CAUSTICS_BLEND = "Floor Caustics", "Floor Caustics Taps", "Floor Caustics Bilinear"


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
    caustics = ground.node_tree.nodes.get(FLOOR_CAUSTICS)
    if caustics is not None:  # the same image at the same place: floor point - floor origin
        local = new_node(nt, "ShaderNodeVectorMath")
        local.operation = "SUBTRACT"
        local.location = (50, -900)
        nt.links.new(hit.outputs["Position"], local.inputs[0])
        for axis, channel in enumerate(("LOC_X", "LOC_Y", "LOC_Z")):
            _transform_driver(local.inputs[1], axis, floor_obj, channel)
        taps = ground.node_tree.nodes.get(FLOOR_TAPS)  # a floor from before reads it in one lookup
        ground_mapping = (taps or caustics).inputs["Vector"].links[0].from_node
        mapping = new_node(nt, "ShaderNodeMapping")
        mapping.location = (150, -900)
        for name in ("Location", "Scale"):
            mapping.inputs[name].default_value = ground_mapping.inputs[name].default_value
        nt.links.new(local.outputs["Vector"], mapping.inputs["Vector"])
        # Read as Cycles reads the floor's (bilinear, no mipmaps): through the detail map the
        # point jumps between pixels, and a mip level chosen by those jumps blurred the pattern
        # (tropical_shallows at 640x360: 0.012-0.016 brighter, docs/light-model.md).
        seen = shading.bilinear_lookup(
            nt, mapping.outputs["Vector"], (300, -900), CAUSTICS_TAPS, CAUSTICS_BLEND, CAUSTICS, caustics.image
        )
        lit = new_node(nt, "ShaderNodeVectorMath")
        lit.operation = "MULTIPLY"
        lit.location = (750, -700)
        nt.links.new(color, lit.inputs[0])
        nt.links.new(seen, lit.inputs[1])
        color = lit.outputs["Vector"]
    nt.links.new(color, surface.inputs["Floor Color"])
    surface.inputs["Floor Plane"].default_value = 1.0
    shading.link_floor_hit(water)


def upgrade_caustics_taps(material):
    """A sea material made before read the floor's caustics with one Linear lookup, which EEVEE
    mipmaps: it gets the four Closest taps new ones have (same source, same image, same use)."""
    nt = material.node_tree
    old = nt.nodes.get(CAUSTICS)
    if old is None or nt.nodes.get(CAUSTICS_TAPS) is not None or not old.inputs["Vector"].is_linked:
        return
    source = old.inputs["Vector"].links[0].from_socket
    targets = [link.to_socket for link in old.outputs["Color"].links]
    image, location = old.image, tuple(old.location)
    nt.nodes.remove(old)
    seen = shading.bilinear_lookup(nt, source, location, CAUSTICS_TAPS, CAUSTICS_BLEND, CAUSTICS, image)
    for target in targets:
        nt.links.new(seen, target)
