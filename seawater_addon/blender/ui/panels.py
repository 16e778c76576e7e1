# SPDX-License-Identifier: GPL-3.0-or-later
"""The "Sea Water" sidebar tab of the 3D View (N panel)."""

from __future__ import annotations

import bpy

from ...core.params import SEA_SPECS, ParameterError
from ...core.waves import band_warning
from ...node_library import node_groups
from .. import compat
from ..look import shading, sky_below
from ..sea import camera_follow, floating, sea_bake, sea_object, sun_link


class _SeaWaterPanel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Sea Water"


class SEAWATER_PT_main(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Sea Water"

    def draw(self, context):
        layout = self.layout
        layout.operator("seawater.add_sea", icon="MOD_OCEAN")
        layout.operator("seawater.add_float", icon="FORCE_BOID")
        obj = context.active_object
        if not sea_object.is_sea(obj):
            layout.label(text="Select a sea to edit it", icon="INFO")


class SEAWATER_PT_sea(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Sea"
    bl_parent_id = "SEAWATER_PT_main"

    @classmethod
    def poll(cls, context):
        return sea_object.is_sea(context.active_object)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        s = context.active_object.seawater  # pyright: ignore[reportAttributeAccessIssue]  registered by props.register_pointers
        if s.error:
            layout.label(text=s.error, icon="ERROR")
        row = layout.row(align=True)
        row.menu("SEAWATER_MT_sea_presets", text="Presets")
        row.operator("seawater.add_sea_preset", text="", icon="ADD")
        row.operator("seawater.add_sea_preset", text="", icon="REMOVE").remove_active = True  # the one last picked
        layout.prop(s, "playback")
        notes = _automatic_notes(context.active_object)
        for spec in SEA_SPECS:
            row = layout.row()
            row.active = spec.name != "cull_sides" or s.cull_behind  # it cuts only with Cull Behind
            row.prop(s, spec.name)
            for note, icon in notes.get(spec.name, ()):
                layout.label(text=note, icon=icon)
            if spec.name == "extent" and s.extent == "HORIZON":
                layout.prop(s, "camera")
                short = camera_follow.clip_shortfall(context.active_object, context.scene)
                if short is not None:
                    layout.label(
                        text=f"Clip end {short[0]:g} m cuts the sea; its horizon is {short[1]:.0f} m away", icon="ERROR"
                    )
                    layout.operator("seawater.fit_clip", icon="VIEW_CAMERA")
                if s.playback == "NUMPY":
                    layout.label(
                        text="Fast playback previews a patch of Size; renders show the horizon sea", icon="INFO"
                    )
        layout.prop(s, "hull")
        layout.prop(s, "in_water")
        layout.operator("seawater.update_sea", icon="FILE_REFRESH")
        obj = context.active_object
        row = layout.row(align=True)
        row.operator("seawater.bake_sea", icon="FILE_CACHE")
        if sea_bake.is_baked(obj):
            row.operator("seawater.free_bake", text="", icon="TRASH")
            stale = sea_bake.stale_reason(obj, context.scene)
            if stale is not None:
                layout.label(text=f"{stale}: bake again or free it", icon="ERROR")


class SEAWATER_PT_float(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Float"
    bl_parent_id = "SEAWATER_PT_main"

    @classmethod
    def poll(cls, context):
        return floating.float_modifier(context.active_object) is not None

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        mod = floating.float_modifier(context.active_object)
        try:
            idents = {n: node_groups.groups.socket_identifier(mod.node_group, n) for n in floating.SETTINGS}
            sea = floating.sea_of(context.active_object)
        except KeyError as e:  # a float group from another version (an appended object): shown, not raised
            layout.label(text=f"This float's node group is not this version's ({e}): Float on Sea again", icon="ERROR")
            return
        if sea is None:
            layout.label(text="It floats on no sea: select it, then a sea, and Float on Sea", icon="ERROR")
        else:
            layout.label(text=f"Floats on {sea.name}", icon="MOD_OCEAN")
        for name, ident in idents.items():
            layout.prop(*compat.modifier_input_ui(mod, ident), text=name)


def _automatic_notes(obj):
    """Per setting, what the sea state made of it and what it warns about: (text, icon) lines.
    Empty for a sea whose settings do not validate (its error shows instead)."""
    try:
        params = sea_object.params_of(obj)
    except ParameterError:
        return {}
    notes = {}
    if params.max_wavelength == 0:
        notes["max_wavelength"] = [(f"Automatic: {params.longest_wavelength:.0f} m", "INFO")]
    band = band_warning(params)
    if band is not None:
        notes.setdefault("max_wavelength", []).append((band, "ERROR"))
    if params.foam_auto and params.choppiness == 0:
        notes["foam_auto"] = [("No foam without Choppiness: the surface never folds", "INFO")]
    elif params.foam_auto:
        threshold = sea_object.foam_threshold(params)
        notes["foam_auto"] = [(f"Foam where the Jacobian is below {threshold:.2f}", "INFO")]
    return notes


class SEAWATER_PT_normal_map(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Normal Map"
    bl_parent_id = "SEAWATER_PT_main"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        s = context.scene.seawater  # pyright: ignore[reportAttributeAccessIssue]  registered by props.register_pointers
        layout.prop(s, "normal_map_resolution")
        layout.prop(s, "normal_map_bump_radius")
        layout.prop(s, "normal_map_size")
        layout.prop(s, "normal_map_path")
        layout.prop(s, "normal_map_overwrite")
        row = layout.row(align=True)
        row.operator("seawater.generate_normal_map", icon="IMAGE_DATA")
        row.operator("seawater.add_normal_map_sphere", text="Add Sphere", icon="MESH_UVSPHERE")


class SEAWATER_PT_shading(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Shading"
    bl_parent_id = "SEAWATER_PT_main"

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return sea_object.is_sea(obj) and shading.surface_node(obj.active_material) is not None

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        node = shading.surface_node(context.active_object.active_material)
        if node is None:  # poll checked it; a draw must never raise
            return
        for name in shading.PANEL_INPUTS:
            layout.prop(shading.setting_socket(node, name), "default_value", text=name)
            if name == "Roughness" and node.inputs[name].default_value == 0 and "Auto Slope Variance" in node.inputs:
                m = node.inputs["Auto Slope Variance"].default_value ** 0.5
                layout.label(text=f"Automatic: m = {m:.3f} (Cox and Munk's slopes for the wind)", icon="INFO")
            if name == "Floor Depth" and node.inputs[name].default_value == 0 and "Sea Depth" in node.inputs:
                depth = node.inputs["Sea Depth"].default_value
                layout.label(text=f"Automatic: the sea's depth, {depth:g} m", icon="INFO")


class SEAWATER_PT_lighting(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Lighting"
    bl_parent_id = "SEAWATER_PT_main"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        scene = context.scene
        layout.prop(scene.seawater, "sun")  # pyright: ignore[reportAttributeAccessIssue]  registered by props
        sun = sun_link.linked_sun(scene)
        if sun is None:
            layout.label(text="No sun linked: the sea's highlight is off", icon="INFO")
        else:
            layout.prop(sun, "rotation_euler", text="Sun Direction")
            layout.prop(sun.data, "angle", text="Angular Size")
            layout.prop(sun.data, "energy", text="Irradiance")
        layout.prop(scene, "world", text="Sky")
        _draw_sky_below(layout, context)


def _draw_sky_below(layout, context):
    """The world's sky below the horizon: its own, or as the sea reflects it (ops_sky)."""
    world = context.scene.world
    if world is not None and sky_below.world_background(world) is None:
        # EEVEE then refracts the sky unbent into Snell's window (look/sky_below.py).
        layout.label(text="EEVEE under water: this sky is not copied", icon="INFO")
    if sky_below.mirrorable_sky(world) is None:
        return
    op = "seawater.sky_below_horizon"
    if not sky_below.is_mirrored(world):
        layout.operator(op, icon="MOD_MIRROR").reflect = True
        return
    ior = sky_below.calm_sea_ior(world)
    text = "Below the horizon: a calm sea's reflection" + (f" (IOR {ior:.3f})" if ior else "")
    layout.label(text=text, icon="MOD_MIRROR")
    row = layout.row(align=True)
    sea = context.active_object
    group = shading.surface_node(sea.active_material) if sea_object.is_sea(sea) else None
    sea_ior = group.inputs["IOR"].default_value if group is not None and "IOR" in group.inputs else None
    if ior is not None and sea_ior is not None and abs(sea_ior - ior) > 1e-6:
        row.operator(op, text="Match the Sea's IOR").reflect = True
    row.operator(op, text="The World's Own Sky").reflect = False


class SEAWATER_PT_render(_SeaWaterPanel, bpy.types.Panel):
    bl_label = "Render"
    bl_parent_id = "SEAWATER_PT_main"
    bl_options = {"DEFAULT_CLOSED"}

    def draw(self, context):
        layout = self.layout
        row = layout.row(align=True)
        row.operator("seawater.setup_render", text="EEVEE Preview").engine = "EEVEE"
        row.operator("seawater.setup_render", text="Cycles Check").engine = "CYCLES"
        layout.prop(context.scene.render, "engine", text="Engine")
        layout.prop(context.scene.render, "resolution_x")
        layout.prop(context.scene.render, "resolution_y")


classes = (
    SEAWATER_PT_main,
    SEAWATER_PT_sea,
    SEAWATER_PT_float,
    SEAWATER_PT_normal_map,
    SEAWATER_PT_shading,
    SEAWATER_PT_lighting,
    SEAWATER_PT_render,
)
