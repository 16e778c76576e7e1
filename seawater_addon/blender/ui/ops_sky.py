# SPDX-License-Identifier: GPL-3.0-or-later
"""The world's sky below the horizon, shown as the sea reflects it (look/sky_below.py)."""

import bpy

from ..look import shading, sky_below
from ..sea import sea_object

LABEL = "Reflect the Sky Below the Horizon"


def offers_mirror(world):
    """Whether ``world`` is a Sky Texture or HDRI world the operator can mirror and has not."""
    return sky_below.mirrorable_sky(world) is not None and not sky_below.is_mirrored(world) and world.library is None


class SEAWATER_OT_sky_below_horizon(sea_object.ActiveSeaPoll, bpy.types.Operator):
    """Show the world's Sky Texture or HDRI below the horizon as a calm sea of the active sea's
    IOR reflects it (a physical sky is dark there, and EEVEE reflects it along the crests), or
    give the world its own sky back"""

    bl_idname = "seawater.sky_below_horizon"
    bl_label = LABEL
    bl_options = {"REGISTER", "UNDO"}

    reflect: bpy.props.BoolProperty(
        name="Reflect",
        default=True,
        description="On: the calm sea's reflection below the horizon; off: the world's own sky there",
    )

    @classmethod
    def poll(cls, context):
        if not super().poll(context):
            return False
        world = context.scene.world
        if sky_below.mirrorable_sky(world) is None:
            cls.poll_message_set("The world's colour is not a Sky Texture or an HDRI (a plain colour needs no mirror)")
            return False
        if world.library is not None:
            cls.poll_message_set("The world is linked from a library and cannot be edited")
            return False
        return True

    def execute(self, context):
        world, sea = context.scene.world, context.active_object
        older = sky_below.is_mirrored(world) and sky_below.calm_sea_ior(world) is None
        if older:  # mirrored before the mirror had its frame and IOR node: nothing to set or undo
            self.report({"ERROR"}, f"{world.name}'s mirror was built by an older Sea Water: delete its nodes first")
            return {"CANCELLED"}
        if not self.reflect:
            if not sky_below.unmirror(world.node_tree):
                self.report({"INFO"}, f"{world.name} already shows its own sky below the horizon")
                return {"CANCELLED"}
            self.report({"INFO"}, f"{world.name} shows its own sky below the horizon again")
            return {"FINISHED"}
        group = shading.surface_node(sea.active_material)
        if group is None or "IOR" not in group.inputs:
            self.report({"ERROR"}, f"{sea.name} has no sea material to take the IOR from")
            return {"CANCELLED"}
        ior = group.inputs["IOR"].default_value
        sky_below.mirror_below_horizon(world.node_tree, sky_below.mirrorable_sky(world), ior)
        msg = f"Below the horizon {world.name} shows its sky as a calm sea of IOR {ior:.3f} reflects it"
        if sea.seawater.extent != "HORIZON":  # pyright: ignore[reportAttributeAccessIssue]  registered by props
            msg += " (past this patch's edge too)"
        self.report({"INFO"}, msg)
        return {"FINISHED"}


classes = (SEAWATER_OT_sky_below_horizon,)
