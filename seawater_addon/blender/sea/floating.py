# SPDX-License-Identifier: GPL-3.0-or-later
"""Objects that float on a sea: the "SeaWater Float" modifier (node_groups/floating.py)."""

from __future__ import annotations

import bpy

from ...core.params import ParameterError
from ...node_library import node_groups
from .. import compat
from . import sea_object

MODIFIER = "SeaWater Float"
SETTINGS = ("Length", "Beam", "Draft", "Damping")  # the float's inputs an artist sets (the panel's)


def float_modifier(obj):
    """The object's float modifier, or None."""
    for mod in getattr(obj, "modifiers", ()):
        if mod.type == "NODES" and mod.node_group is not None and mod.node_group.name == node_groups.floating.NAME:
            return mod
    return None


def sea_of(obj):
    """The sea ``obj`` floats on (its float's Waves object's parent), or None."""
    mod = float_modifier(obj)
    if mod is None:
        return None
    waves = compat.modifier_input(mod, node_groups.groups.socket_identifier(mod.node_group, "Waves"))
    sea = getattr(waves, "parent", None)
    return sea if sea_object.is_sea(sea) else None


def floats_before_waves():
    """(object, sea) of the floats a file saved before floats read the Waves object (float group
    version < 3, whose "Sea" input was the sea itself); read before migrate() rebuilds the group."""
    tree = node_groups.groups.local_tree(node_groups.floating.NAME)
    if tree is None or tree.get(node_groups.groups.VERSION_KEY, 0) >= 3:
        return []
    ident = node_groups.groups.socket_identifier(tree, "Sea")
    return [(o, compat.modifier_input(m, ident)) for o in bpy.data.objects for m in o.modifiers if _uses(m, tree)]


def _uses(mod, tree):
    return mod.type == "NODES" and mod.node_group == tree


def relink(floats):
    """After the float group is rebuilt: each old float reads its sea's Waves object."""
    ident = node_groups.groups.socket_identifier(node_groups.floating.ensure(), "Waves")
    for obj, sea in floats:
        if sea_object.is_sea(sea):
            compat.set_modifier_input(float_modifier(obj), ident, sea_object.waves_object(sea))
            obj.update_tag()


def add_float(obj, sea, length=None, beam=None, draft=None, damping=0.0):
    """Float ``obj`` on ``sea``: a last modifier that moves its geometry with the surface.

    ``length`` (along +Y) and ``beam`` (along X) default to the object's own extent, ``draft`` to
    a fifth of its height (the hull sits that deep below the mean surface under it); ``damping``
    (seconds, 0: none) low-passes the motion (node_groups.floating)."""
    if obj is None or obj.type != "MESH":
        raise ParameterError(f"float: expected a mesh object, got {getattr(obj, 'type', obj)!r}")
    if sea is None or not sea_object.is_sea(sea):
        raise ParameterError(f"sea: expected a sea object, got {getattr(sea, 'name', sea)!r}")
    if obj == sea:
        raise ParameterError("float: a sea cannot float on itself")
    dims = obj.dimensions
    values = {
        "Length": length if length is not None else max(dims.y, 0.01),
        "Beam": beam if beam is not None else max(dims.x, 0.01),
        "Draft": draft if draft is not None else 0.2 * dims.z,
        "Damping": damping,
    }
    for name, v in values.items():
        lo, hi = next(row[3:5] for row in node_groups.floating.INPUTS if row[0] == name)
        if not lo <= v <= hi:
            unit = "seconds" if name == "Damping" else "metres"
            raise ParameterError(f"{name.lower()}: expected a number {lo:g}..{hi:g} {unit}, got {v:g}")
    tree = node_groups.floating.ensure()
    mod = float_modifier(obj) or obj.modifiers.new(MODIFIER, "NODES")
    mod.node_group = tree
    ident = node_groups.groups.socket_identifier
    compat.set_modifier_input(mod, ident(tree, "Waves"), sea_object.waves_object(sea))
    for name, v in values.items():
        compat.set_modifier_input(mod, ident(tree, name), float(v))
    return mod
