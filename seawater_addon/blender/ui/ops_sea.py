# SPDX-License-Identifier: GPL-3.0-or-later
"""Operators that create and edit seas."""

import bpy

from ...core.params import SEA, ParameterError, SeaParams
from ..batch import render_setup
from ..look import shading
from ..sea import camera_follow, derive, floating, sea_object, sun_link
from . import ops_sky
from .props import blender_property


def can_add(cls, context, what):
    """An add operator's poll: Object Mode and an editable active collection, or say why not."""
    if context.mode != "OBJECT":
        cls.poll_message_set(f"Switch to Object Mode to add {what}")
        return False
    if context.collection is None or context.collection.library is not None:
        cls.poll_message_set("The active collection is linked from a library and cannot be edited")
        return False
    return True


class SEAWATER_OT_add_sea(bpy.types.Operator):
    """Add a sea: a grid displaced by ocean-spectrum waves (Geometry Nodes)"""

    bl_idname = "seawater.add_sea"
    bl_label = "Add Sea"
    bl_options = {"REGISTER", "UNDO"}

    extent: blender_property(SEA["extent"])
    detail: blender_property(SEA["detail"])
    size: blender_property(SEA["size"])
    resolution: blender_property(SEA["resolution"])
    waves: blender_property(SEA["waves"])
    spectrum: blender_property(SEA["spectrum"])
    wind_speed: blender_property(SEA["wind_speed"])
    seed: blender_property(SEA["seed"])

    @classmethod
    def poll(cls, context):
        return can_add(cls, context, "a sea")

    def execute(self, context):
        scene = context.scene
        try:
            params = SeaParams(
                extent=self.extent,
                detail=self.detail,
                size=self.size,
                resolution=self.resolution,
                waves=self.waves,
                spectrum=self.spectrum,
                wind_speed=self.wind_speed,
                seed=self.seed,
            )
            material = shading.sea_material(params, scene=scene)
            obj = sea_object.create_sea(context.collection, params, material=material)
            camera_follow.update_inputs(obj, scene)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        obj.location = scene.cursor.location
        notes = []
        in_water = sea_object.gather_in_water(obj, scene, context.collection)
        if in_water is not None:
            names = ", ".join(repr(o.name) for o in in_water.objects)
            notes.append(f"put {names} in {in_water.name!r}: EEVEE sees them under the water as Cycles does")
        clip = camera_follow.fit_default_clip(obj, scene)
        if clip is not None:
            notes.append(f"set the camera's clip end to {clip:g} m so the sea reaches the horizon")
        sun = sun_link.pick_sun(scene, context.active_object)
        if sun is None:
            sun = sun_link.add_sun(context.collection)
            notes.append(f"added the sun {sun.name!r} for its highlight")
        settings = scene.seawater  # pyright: ignore[reportAttributeAccessIssue]  registered by props
        if settings.sun == sun:
            sun_link.wire(scene)
        else:
            settings.sun = sun  # its update wires every sea material of the scene
        notes += [f"turned on {what}" for what in render_setup.enable_preview(scene)]
        if params.extent == "HORIZON" and ops_sky.offers_mirror(scene.world):
            notes.append(f"Lighting > {ops_sky.LABEL} shows the world's sky there as the sea reflects it")
        for o in context.selected_objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        self.report(
            {"INFO"}, f"Added the sea {obj.name!r} following the sun {sun.name!r}" + "".join(f"; {n}" for n in notes)
        )
        return {"FINISHED"}


class SEAWATER_OT_update_sea(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Rebuild the active sea's waves from its settings"""

    bl_idname = "seawater.update_sea"
    bl_label = "Update Sea"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = context.active_object
        if not derive.update_sea(obj, context.scene):
            self.report({"ERROR"}, obj.seawater.error)  # pyright: ignore[reportAttributeAccessIssue]  registered by props.register_pointers
            return {"CANCELLED"}
        return {"FINISHED"}


class SEAWATER_OT_fit_clip(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Move the camera's clip end out to the horizon so the sea reaches it"""

    bl_idname = "seawater.fit_clip"
    bl_label = "Fit Clip End to the Horizon"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = context.active_object
        clip = camera_follow.fit_clip(obj, context.scene)
        if clip is None:
            self.report({"INFO"}, "The camera's clip end already shows the sea to the horizon")
            return {"CANCELLED"}
        self.report({"INFO"}, f"Set the camera's clip end to {clip:g} m")
        return {"FINISHED"}


def _float_targets(context):
    """(the sea, the meshes to float on it) from the selection: the active object if it is a
    sea, else the one selected sea; every other selected mesh floats."""
    selected = list(context.selected_objects)
    seas = [o for o in selected if sea_object.is_sea(o)]
    active = context.active_object
    sea = active if sea_object.is_sea(active) else (seas[0] if len(seas) == 1 else None)
    return sea, [o for o in selected if o.type == "MESH" and not sea_object.is_sea(o)]


class SEAWATER_OT_add_float(bpy.types.Operator):
    """Float the selected objects on the selected sea: they heave, pitch and roll with its surface"""

    bl_idname = "seawater.add_float"
    bl_label = "Float on Sea"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        if context.mode != "OBJECT":
            cls.poll_message_set("Switch to Object Mode to float objects")
            return False
        sea, floats = _float_targets(context)
        if sea is None:
            cls.poll_message_set("Select one sea (make it active) and the objects to float on it")
            return False
        if not floats:
            cls.poll_message_set("Select the mesh objects to float, then the sea")
            return False
        return True

    def execute(self, context):
        sea, floats = _float_targets(context)
        try:
            for obj in floats:
                floating.add_float(obj, sea)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"Floating {', '.join(repr(o.name) for o in floats)} on {sea.name!r}")
        return {"FINISHED"}


classes = (SEAWATER_OT_add_sea, SEAWATER_OT_update_sea, SEAWATER_OT_fit_clip, SEAWATER_OT_add_float)
