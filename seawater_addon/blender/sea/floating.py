# SPDX-License-Identifier: GPL-3.0-or-later
"""Objects that float on a sea: the "SeaWater Float" modifier (node_groups/floating.py)."""

from __future__ import annotations

from ...core.params import ParameterError
from ...node_library import node_groups
from .. import compat
from . import sea_object

MODIFIER = "SeaWater Float"


def float_modifier(obj):
    """The object's float modifier, or None."""
    for mod in getattr(obj, "modifiers", ()):
        if mod.type == "NODES" and mod.node_group is not None and mod.node_group.name == node_groups.floating.NAME:
            return mod
    return None


def add_float(obj, sea, length=None, beam=None, draft=None):
    """Float ``obj`` on ``sea``: a last modifier that moves its geometry with the surface.

    ``length`` (along +Y) and ``beam`` (along X) default to the object's own extent, ``draft`` to
    a fifth of its height (the hull sits that deep below the mean surface under it)."""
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
    }
    for name, v in values.items():
        lo, hi = next(row[3:5] for row in node_groups.floating.INPUTS if row[0] == name)
        if not lo <= v <= hi:
            raise ParameterError(f"{name.lower()}: expected a number {lo:g}..{hi:g} metres, got {v:g}")
    tree = node_groups.floating.ensure()
    mod = float_modifier(obj) or obj.modifiers.new(MODIFIER, "NODES")
    mod.node_group = tree
    ident = node_groups.groups.socket_identifier
    compat.set_modifier_input(mod, ident(tree, "Sea"), sea)
    for name, v in values.items():
        compat.set_modifier_input(mod, ident(tree, name), float(v))
    return mod
