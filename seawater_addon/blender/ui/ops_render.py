# SPDX-License-Identifier: GPL-3.0-or-later
"""Render setup for the sea: EEVEE as the real-time preview, Cycles as the check."""

import bpy

from ..batch import render_setup
from ..sea import sun_link


class SEAWATER_OT_setup_render(bpy.types.Operator):
    """Configure the render engine for the sea (ray tracing, refraction, shadows, samples)"""

    bl_idname = "seawater.setup_render"
    bl_label = "Set Up Render"
    bl_options = {"REGISTER", "UNDO"}

    engine: bpy.props.EnumProperty(
        name="Engine",
        items=[("EEVEE", "EEVEE Preview", "Real-time preview"), ("CYCLES", "Cycles Check", "Path-traced check")],
    )
    samples: bpy.props.IntProperty(name="Samples", default=16, min=1, max=65536)

    def execute(self, context):
        render_setup.configure(
            context.scene, self.engine, samples=self.samples, sun=sun_link.linked_sun(context.scene), file_format=None
        )
        self.report({"INFO"}, f"{self.engine} set up for the sea ({self.samples} samples)")
        return {"FINISHED"}


classes = (SEAWATER_OT_setup_render,)
