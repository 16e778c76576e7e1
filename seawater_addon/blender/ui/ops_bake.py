# SPDX-License-Identifier: GPL-3.0-or-later
"""Bake a sea for playback, and free the bake."""

import os
import shutil

import bpy

from ...core import bake_plan
from ...core.params import ParameterError
from ..sea import camera_follow, sea_bake, sea_object


def _run_bake_operator(op, obj):
    """Blender's own bake operators are the only API for bakes; they need the object in context."""
    bake = sea_bake.bake_of(obj)
    # The stubs' ContextTempOverride lacks __enter__/__exit__; it is Blender's documented context manager.
    with bpy.context.temp_override(object=obj, active_object=obj, selected_objects=[obj]):  # pyright: ignore[reportGeneralTypeIssues]
        return op(session_uid=obj.session_uid, modifier_name=sea_object.sea_modifier(obj).name, bake_id=bake.bake_id)


# Blender's own bake operators are not undoable either: the baked frames live outside undo.
class SEAWATER_OT_bake_sea(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Bake the active sea over the scene's frame range: playback reads the stored surface"""

    bl_idname = "seawater.bake_sea"
    bl_label = "Bake Sea"
    bl_options = {"REGISTER"}

    target: bpy.props.EnumProperty(
        name="Target",
        items=[
            ("PACKED", "Packed", "Keep the bake in the .blend (small seas; plays without the add-on)"),
            ("DISK", "Disk", "Write the bake to a folder (large seas)"),
        ],
        default="PACKED",
    )
    directory: bpy.props.StringProperty(
        name="Directory",
        subtype="DIR_PATH",
        options={"PATH_SUPPORTS_BLEND_RELATIVE"},
        description="Folder for a disk bake (default: beside the .blend)",
    )

    def execute(self, context):
        obj, scene = context.active_object, context.scene
        first, last = scene.frame_start, scene.frame_end
        directory = bpy.path.abspath(self.directory) if self.directory else ""
        try:
            params = sea_object.params_of(obj)
            free = None
            if self.target == "DISK":
                if not directory and not bpy.data.filepath:
                    raise ParameterError("directory: expected a folder for the bake, or save the .blend first")
                where = directory or os.path.dirname(bpy.data.filepath)
                os.makedirs(where, exist_ok=True)
                free = shutil.disk_usage(where).free
            angle = camera_follow.pixel_angle(scene, camera_follow.followed_camera(obj, scene))
            vertices = bake_plan.sea_vertices(params, angle)
            horizon = params.extent == "HORIZON"
            need = bake_plan.check_bake(vertices, first, last, self.target, free, horizon)
        except (ParameterError, OSError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        s = obj.seawater  # pyright: ignore[reportAttributeAccessIssue]  registered by props.register_pointers
        if s.playback == "NUMPY":  # the bake plays faster than the numpy preview
            s.playback = "NODES"
        sea_bake.configure(obj, first, last, self.target, directory)
        if _run_bake_operator(bpy.ops.object.geometry_node_bake_single, obj) != {"FINISHED"}:
            self.report({"ERROR"}, "Blender's bake did not finish (see the console)")
            return {"CANCELLED"}
        sea_bake.remember(obj, first, last, self.target, sea_bake.camera_path(obj, scene, first, last))
        along = " along the camera's animation" if obj.seawater.extent == "HORIZON" else ""  # pyright: ignore[reportAttributeAccessIssue]
        self.report({"INFO"}, f"Baked frames {first}-{last}{along} (up to {need / 2**20:.1f} MiB)")
        return {"FINISHED"}


class SEAWATER_OT_free_bake(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Delete the active sea's bake: the waves are evaluated live again"""

    bl_idname = "seawater.free_bake"
    bl_label = "Free Bake"
    bl_options = {"REGISTER"}

    @classmethod
    def poll(cls, context):
        if not super().poll(context):
            return False
        if not sea_bake.is_baked(context.active_object):
            cls.poll_message_set("The active sea has no bake to free")
            return False
        return True

    def execute(self, context):
        obj = context.active_object
        _run_bake_operator(bpy.ops.object.geometry_node_bake_delete_single, obj)
        sea_bake.forget(obj)
        self.report({"INFO"}, "Bake freed: the waves are live again")
        return {"FINISHED"}


classes = (SEAWATER_OT_bake_sea, SEAWATER_OT_free_bake)
