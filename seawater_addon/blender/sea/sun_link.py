# SPDX-License-Identifier: GPL-3.0-or-later
"""The scene's sun as a link: ``Scene.seawater.sun`` drives every sea material's highlight.

The highlight is the material's own Eq. 5 term, fed through drivers from the linked sun (its
+Z axis, strength and colour; see shading.follow_sun), so moving the sun moves the highlight
without Python. While a sun is linked its own specular is switched off (it would be counted
twice); it gets it back when it is unlinked. With no sun linked, the highlight is off.
"""

from typing import cast

import bpy

from ..look import floor, shading

HIGHLIGHT_INPUTS = ("Sun Direction", "Sun Color", "Sun Irradiance")
WIRED = "seawater_sun_wired"  # on the scene: its sea materials follow a sun


def is_sun(obj) -> bool:
    return obj is not None and isinstance(obj.data, bpy.types.SunLight)


def linked_sun(scene):
    """The linked sun when it is in the scene, else None."""
    sun = scene.seawater.sun
    return sun if sun is not None and scene.objects.get(sun.name) is sun else None


def pick_sun(scene, active=None):
    """The sun a new sea should follow: the active object if it is a sun (the artist picked it),
    the sun already linked, the scene's first sun, or None."""
    if is_sun(active):
        return active
    return linked_sun(scene) or next((o for o in scene.objects if is_sun(o)), None)


def add_sun(collection, name="Sun"):
    """A sun 40 degrees up, from the south-west, of a clear afternoon's irradiance (W/m^2 in
    Blender's units: 4 is what the sample scenes use)."""
    data = cast(bpy.types.SunLight, bpy.data.lights.new(name, "SUN"))
    data.energy = 4.0
    data.angle = 0.00925  # the sun's 0.53 degree disc, in radians
    sun = bpy.data.objects.new(name, data)
    sun.rotation_euler = (0.87, 0.0, 0.79)
    collection.objects.link(sun)
    return sun


def sea_materials(scene):
    """The sea materials of the scene's objects."""
    return {o.active_material for o in scene.objects if shading.surface_node(o.active_material) is not None}


def unfollow(material):
    """Remove the sun's drivers from a sea material and turn its highlight off."""
    node = shading.surface_node(material)
    for name in HIGHLIGHT_INPUTS:
        node.inputs[name].driver_remove("default_value")
    node.inputs["Sun Irradiance"].default_value = 0.0


def wire(scene):
    """Make every sea material of ``scene`` follow its linked sun, or turn the highlight off."""
    sun = linked_sun(scene)
    for other in scene.objects:
        if other is not sun and shading.TAKEN in other:
            shading.release_sun(other)
    for material in sea_materials(scene):
        unfollow(material)
        if sun is not None:
            shading.follow_sun(material, sun)
    for material in {o.active_material for o in scene.objects if floor.floor_node(o.active_material) is not None}:
        floor.follow_sun(material, sun)  # the sun's way down to the floor
    scene[WIRED] = sun is not None


def check(scene):
    """After an edit: a linked sun that left the scene (deleted, unlinked) is unlinked, and the
    highlight of a scene whose sun is gone is turned off."""
    s = scene.seawater
    if s.sun is not None and linked_sun(scene) is None:
        s.sun = None  # its update wires the scene again
    elif s.sun is None and scene.get(WIRED):
        wire(scene)
