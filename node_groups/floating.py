# SPDX-License-Identifier: GPL-3.0-or-later
"""The "SeaWater Float" Geometry Nodes group: an object's geometry heaves, pitches and rolls
with the sea it floats on, in renders and saved files without Python.

The sea's evaluated surface comes in through Object Info (relative to the floating object), so
the float rides exactly the surface that renders, choppy horizontal motion and a horizon sea's
level of detail included. Four hull points, half a ``Length`` fore and aft along +Y and half a
``Beam`` to port (-X) and starboard (+X), are found on it by vertical rays; the object rises to
their mean height less ``Draft``, and tilts by their differences:

    pitch (about X) = atan2(h_bow - h_stern, Length)
    roll (about Y)  = atan2(h_port - h_starboard, Beam)

A point off the sea (no hit) counts as height 0. The object's own transform is not touched: the
modifier moves its geometry in object space, so the object is expected level (no rotation about
X or Y) and its origin at the waterline.
"""

from __future__ import annotations

from . import expr
from .groups import ensure_tree

NAME = "SeaWater Float"
VERSION = 2  # 2: one Transform node (rotation, then translation) instead of two
INPUTS = (
    ("Geometry", "GEOMETRY", None),
    ("Sea", "OBJECT", None),
    ("Length", "FLOAT", 4.0, 0.01, 1000.0),
    ("Beam", "FLOAT", 1.5, 0.01, 1000.0),
    ("Draft", "FLOAT", 0.3, -100.0, 100.0),
)
OUTPUTS = (("Geometry", "GEOMETRY"), ("Heave", "FLOAT"), ("Pitch", "FLOAT"), ("Roll", "FLOAT"))
RAY_HEIGHT = 10000.0  # metres above the hull point each ray starts: above any wave


def ensure():
    """The float node group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "GeometryNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def _surface_height(b, sea_geometry, x, y, depth):
    """The sea's height at (x, y) (object space): one vertical ray, evaluated on a single point."""
    start = b.node("ShaderNodeCombineXYZ", depth=depth)
    b.link(x.socket, start.inputs["X"])
    b.link(y.socket, start.inputs["Y"])
    start.inputs["Z"].default_value = RAY_HEIGHT
    ray = b.node("GeometryNodeRaycast", depth=depth + 1, data_type="FLOAT")
    b.link(sea_geometry, ray.inputs["Target Geometry"])
    b.link(start.outputs["Vector"], ray.inputs["Source Position"])
    ray.inputs["Ray Direction"].default_value = (0.0, 0.0, -1.0)
    ray.inputs["Ray Length"].default_value = 2.0 * RAY_HEIGHT
    z = b.node("ShaderNodeSeparateXYZ", depth=depth + 2)
    b.link(ray.outputs["Hit Position"], z.inputs["Vector"])
    hit_z = b.node("ShaderNodeMath", depth=depth + 3, operation="MULTIPLY")
    b.link(z.outputs["Z"], hit_z.inputs[0])
    b.link(ray.outputs["Is Hit"], hit_z.inputs[1])
    # A field needs a geometry to be evaluated on: one point, read back as a single value.
    point = b.node("GeometryNodePoints", depth=depth + 3)
    point.inputs["Count"].default_value = 1
    sample = b.node("GeometryNodeSampleIndex", depth=depth + 4, data_type="FLOAT", domain="POINT")
    b.link(point.outputs["Points"], sample.inputs["Geometry"])
    b.link(hit_z.outputs["Value"], expr.input_socket(sample, "Value"))
    return expr.Sock(b, expr.output_socket(sample, "Value"))


def _build(tree):
    b = expr.Builder(tree)
    S = expr.Sock
    gin = b.node("NodeGroupInput", depth=0)
    info = b.node("GeometryNodeObjectInfo", depth=1, transform_space="RELATIVE")
    b.link(gin.outputs["Sea"], info.inputs["Object"])
    sea_geometry = info.outputs["Geometry"]
    half_l, half_b = S(b, gin.outputs["Length"]) * 0.5, S(b, gin.outputs["Beam"]) * 0.5
    zero = half_l * 0.0
    bow = _surface_height(b, sea_geometry, zero, half_l, depth=3)
    stern = _surface_height(b, sea_geometry, zero, -half_l, depth=3)
    port = _surface_height(b, sea_geometry, -half_b, zero, depth=3)
    starboard = _surface_height(b, sea_geometry, half_b, zero, depth=3)
    heave = (bow + stern + port + starboard) * 0.25 - S(b, gin.outputs["Draft"])
    pitch = expr.atan2(bow - stern, S(b, gin.outputs["Length"]))
    roll = expr.atan2(port - starboard, S(b, gin.outputs["Beam"]))

    euler = b.node("ShaderNodeCombineXYZ", depth=12)
    b.link(pitch.socket, euler.inputs["X"])
    b.link(roll.socket, euler.inputs["Y"])
    lift = b.node("ShaderNodeCombineXYZ", depth=12)
    b.link(heave.socket, lift.inputs["Z"])
    # Transform Geometry rotates about the origin before it translates: the hull tilts about its
    # waterline point, then lifts, in one pass over its vertices.
    move = b.node("GeometryNodeTransform", depth=13)
    b.link(gin.outputs["Geometry"], move.inputs["Geometry"])
    b.link(euler.outputs["Vector"], move.inputs["Rotation"])
    b.link(lift.outputs["Vector"], move.inputs["Translation"])
    gout = b.node("NodeGroupOutput", depth=15)
    b.link(move.outputs["Geometry"], gout.inputs["Geometry"])
    b.link(heave.socket, gout.inputs["Heave"])
    b.link(pitch.socket, gout.inputs["Pitch"])
    b.link(roll.socket, gout.inputs["Roll"])
