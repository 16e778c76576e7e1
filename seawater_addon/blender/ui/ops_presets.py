# SPDX-License-Identifier: GPL-3.0-or-later
"""Sea presets through Blender's preset system: built-ins plus the artist's own."""

import bpy
from bl_operators.presets import AddPresetBase

from ...core.params import SEA_SPECS, ParameterError, check_shading
from ...core.presets import PRESETS, preset_sea
from ..look import shading
from ..sea import derive, sea_object

SUBDIR = "seawater/sea"


def apply_preset(obj, name):
    """Set a sea's settings (and its material's colours) from a built-in preset, then derive
    everything else from them (a sea in an error state is fixed by a preset that fixes it)."""
    p = PRESETS[name]
    current = {s.name: getattr(obj.seawater, s.name) for s in SEA_SPECS}  # raw: valid or not
    sea_object.set_params(obj, preset_sea(name, current))
    derive.update_sea(obj)
    if shading.surface_node(obj.active_material) is not None:
        shading.apply_shading(obj.active_material, check_shading(p["shading"]), only=p["shading"])


class SEAWATER_OT_apply_preset(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Apply a built-in sea preset to the active sea"""

    bl_idname = "seawater.apply_preset"
    bl_label = "Apply Sea Preset"
    bl_options = {"REGISTER", "UNDO"}

    name: bpy.props.EnumProperty(
        name="Preset", items=[(k, k.replace("_", " ").title(), v["description"]) for k, v in PRESETS.items()]
    )

    poll_message = "Select a sea to apply a preset to"

    def execute(self, context):
        try:
            apply_preset(context.active_object, self.name)
        except ParameterError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class SEAWATER_MT_sea_presets(bpy.types.Menu):
    bl_label = "Sea Presets"
    preset_subdir = SUBDIR
    preset_operator = "script.execute_preset"

    def draw(self, context: bpy.types.Context):
        layout = self.layout
        for key, _p in PRESETS.items():
            layout.operator("seawater.apply_preset", text=key.replace("_", " ").title()).name = key
        layout.separator()
        bpy.types.Menu.draw_preset(self, context)  # the artist's saved presets


# What a saved preset holds: the sea's settings but its grid, and the Shading panel's values.
SAVED_SEA = tuple(s.name for s in SEA_SPECS if s.name not in ("resolution", "size"))


def preset_lines(obj):
    """The Python a saved preset runs (Blender's preset format): the sea's settings, then, on a sea
    with the sea material, the Shading panel's inputs (as the built-in presets set colours)."""
    lines = ["import bpy", "sea = bpy.context.active_object.seawater"]
    lines += [f"sea.{name} = {getattr(obj.seawater, name)!r}" for name in SAVED_SEA]
    node = shading.surface_node(obj.active_material)
    if node is not None:
        lines += [
            "material = bpy.context.active_object.active_material",
            "tree = material.node_tree if material else None",
            f"surface = tree.nodes.get({shading.GROUP_NODE!r}) if tree else None",
            "",
            "",
            "def setting(name):  # shading.setting_socket: a Value node feeding the input holds it",
            "    socket = surface.inputs[name]",
            "    source = socket.links[0].from_node if socket.is_linked else None",
            "    return source.outputs[0] if source is not None and source.bl_idname == 'ShaderNodeValue' else socket",
            "",
            "",
            "if surface is not None:",
        ]
        for name in shading.PANEL_INPUTS:
            value = shading.setting_socket(node, name).default_value
            value = tuple(value) if hasattr(value, "__len__") else value
            lines.append(f"    setting({name!r}).default_value = {value!r}")
    return "\n".join(lines) + "\n"


class SEAWATER_OT_add_sea_preset(sea_object.ActiveSeaPoll, AddPresetBase, bpy.types.Operator):
    """Save the active sea's settings and shading as a preset (or remove one)"""

    bl_idname = "seawater.add_sea_preset"
    bl_label = "Add Sea Preset"
    preset_menu = "SEAWATER_MT_sea_presets"
    preset_subdir = SUBDIR
    poll_message = "Select a sea to save its settings"

    def add(self, context, filepath):  # AddPresetBase writes the file through this when it exists
        with open(filepath, "w", encoding="utf-8") as f:
            f.write(preset_lines(context.active_object))


classes = (SEAWATER_OT_apply_preset, SEAWATER_MT_sea_presets, SEAWATER_OT_add_sea_preset)
