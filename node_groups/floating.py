# SPDX-License-Identifier: GPL-3.0-or-later
"""The "SeaWater Float" Geometry Nodes group: an object's geometry heaves, pitches and rolls
with the sea it floats on, in renders and saved files without Python.

The float evaluates the sea's height field itself (Eq. 1, node_groups.waves), from the sea's
wave table: a mesh object that shares the sea's wave-table mesh and is parented to it (the
sea's *Waves* object, seawater_addon.blender.sea.sea_object.waves_object), read through
Object Info. It does not read the sea's surface, so a sea may cut its surface under a hull that
floats on it (a dry hull) without a dependency cycle, and the float rides the analytic surface
that ``seawater_addon.api.height_at`` gives, wherever the camera is.

Four hull points, half a ``Length`` fore and aft along +Y and half a ``Beam`` to port (-X) and
starboard (+X), are found on the surface (with choppy waves, the rest point under each is found
by a fixed-point iteration, as core.waves.surface_at does); the object rises to their mean
height less ``Draft``, and tilts by their differences:

    pitch (about X) = atan2(h_bow - h_stern, Length)
    roll (about Y)  = atan2(h_port - h_starboard, Beam)

``Damping`` (seconds) low-passes the four heights over past instants, stateless like the
lingering foam: h = sum_k w_k h(t - k D) / sum_k w_k with w_k = exp(-FOAM_SPAN k / SAMPLES) and
D = FOAM_SPAN Damping / SAMPLES, an exponential filter of time constant Damping; 0 rides the
surface as it is. The object's own transform is not touched: the modifier moves its geometry in
object space, so the object is expected level (no rotation about X or Y) and its origin at the
waterline.
"""

from __future__ import annotations

from . import expr, waves
from .expr import equal, exp, greater
from .groups import ensure_tree
from .sea import TERMS, WAVE_COLUMNS

NAME = "SeaWater Float"
VERSION = 3  # 2: one Transform node (rotation, then translation) instead of two
# 3: the height field from the sea's wave table (the Waves object), not rays at its surface; Damping
INPUTS = (
    ("Geometry", "GEOMETRY", None),
    ("Waves", "OBJECT", None),
    ("Length", "FLOAT", 4.0, 0.01, 1000.0),
    ("Beam", "FLOAT", 1.5, 0.01, 1000.0),
    ("Draft", "FLOAT", 0.3, -100.0, 100.0),
    ("Damping", "FLOAT", 0.0, 0.0, 60.0),
)
OUTPUTS = (("Geometry", "GEOMETRY"), ("Heave", "FLOAT"), ("Pitch", "FLOAT"), ("Roll", "FLOAT"))
# The sea's own settings the float needs, stored on every row of the wave table (sea_object).
SEA_COLUMNS = ("choppiness", "time_scale", "time_offset", "loop_period")
SAMPLES = 8  # instants the damping averages
ITERATIONS = 12  # fixed-point steps to the rest point under a hull point (as core.waves.surface_at)
HULL_POINTS = ("bow", "stern", "port", "starboard")


def ensure():
    """The float node group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "GeometryNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def hull_point(i, length, beam):
    """Object-space (x, y) of hull point i (HULL_POINTS order)."""
    return beam * 0.5 * (equal(i, 3.0) - equal(i, 2.0)), length * 0.5 * (equal(i, 0.0) - equal(i, 1.0))


def lowpass_weight(k, samples):
    """The weight of the k-th past instant, normalised over ``samples`` instants."""
    rate = waves.FOAM_SPAN / SAMPLES
    return exp(k * -rate) * (1.0 - exp(-rate)) / (1.0 - exp(samples * -rate))


def _column(b, table, name, index, depth):
    attr = b.node("GeometryNodeInputNamedAttribute", depth=depth, data_type="FLOAT")
    attr.inputs["Name"].default_value = name
    sample = b.node("GeometryNodeSampleIndex", depth=depth + 1, data_type="FLOAT", domain="POINT")
    b.link(table, sample.inputs["Geometry"])
    b.link(attr.outputs["Attribute"], sample.inputs["Value"])
    if isinstance(index, expr.Sock):
        b.link(index.socket, sample.inputs["Index"])
    return expr.Sock(b, sample.outputs["Value"])


def _wave_sum(b, table, count, x, y, t, chop, names, depth):
    """Sums of the named terms (of waves.wave_factors: H, Dx, Dy...) over the wave table, as fields."""
    S = expr.Sock
    zin = b.node("GeometryNodeRepeatInput", depth=depth)
    zout = b.node("GeometryNodeRepeatOutput", depth=depth + 10)
    zin.pair_with_output(zout)
    zout.repeat_items.clear()
    for name in names:
        zout.repeat_items.new("FLOAT", name)
    b.link(count, zin.inputs["Iterations"])
    for name in names:
        zin.inputs[name].default_value = 0.0
    i = S(b, zin.outputs["Iteration"])
    amp, kx, ky, omega, phase = (_column(b, table, c, i, depth + 1) for c in WAVE_COLUMNS)
    factors = dict(zip(TERMS, waves.wave_factors(x, y, t, amp, kx, ky, omega, phase, chop), strict=True))
    for name in names:
        b.link(waves.accumulate(S(b, zin.outputs[name]), factors[name]).socket, zout.inputs[name])
    return {name: S(b, zout.outputs[name]) for name in names}


def _position(b, depth):
    pos = b.node("GeometryNodeInputPosition", depth=depth)
    sep = b.node("ShaderNodeSeparateXYZ", depth=depth + 1)
    b.link(pos.outputs["Position"], sep.inputs["Vector"])
    return expr.Sock(b, sep.outputs["X"]), expr.Sock(b, sep.outputs["Y"])


def _vector(b, x, y, z, depth):
    vec = b.node("ShaderNodeCombineXYZ", depth=depth)
    for axis, v in zip("XYZ", (x, y, z), strict=True):
        if isinstance(v, expr.Sock):
            b.link(v.socket, vec.inputs[axis])
    return vec.outputs["Vector"]


def _transform(b, matrix, vector, depth):
    node = b.node("FunctionNodeTransformPoint", depth=depth)
    b.link(vector, node.inputs["Vector"])
    b.link(matrix, node.inputs["Transform"])
    sep = b.node("ShaderNodeSeparateXYZ", depth=depth + 1)
    b.link(node.outputs["Vector"], sep.inputs["Vector"])
    return tuple(expr.Sock(b, sep.outputs[a]) for a in "XYZ")


def _build(tree):
    b = expr.Builder(tree)
    S = expr.Sock
    gin = b.node("NodeGroupInput", depth=0)
    info = b.node("GeometryNodeObjectInfo", depth=1, transform_space="RELATIVE")
    b.link(gin.outputs["Waves"], info.inputs["Object"])
    table = info.outputs["Geometry"]
    size = b.node("GeometryNodeAttributeDomainSize", depth=2, component="MESH")
    b.link(table, size.inputs["Geometry"])
    count = size.outputs["Point Count"]
    chop, scale, offset, period = (_column(b, table, c, None, 2) for c in SEA_COLUMNS)
    length, beam = S(b, gin.outputs["Length"]), S(b, gin.outputs["Beam"])
    damping = S(b, gin.outputs["Damping"])

    # One point per hull point and past instant: index = 4 k + i.
    samples = 1.0 + (SAMPLES - 1.0) * greater(damping, 0.0)
    points = b.node("GeometryNodePoints", depth=4)
    b.link((samples * 4.0).socket, points.inputs["Count"])
    index = S(b, b.node("GeometryNodeInputIndex", depth=3).outputs["Index"])
    k = expr.floor(index * 0.25)
    i = index - k * 4.0
    clock = b.node("GeometryNodeInputSceneTime", depth=3)
    seconds = waves.foam_history_time(S(b, clock.outputs["Seconds"]), k, SAMPLES, damping)
    t = waves.wrap_time(seconds * scale + offset, period)
    # The hull point in the sea's own space (Object Info's transform takes the sea's to this one's).
    to_self = info.outputs["Transform"]
    invert = b.node("FunctionNodeInvertMatrix", depth=3)
    b.link(to_self, invert.inputs["Matrix"])
    hx, hy = hull_point(i, length, beam)
    tx, ty, _ = _transform(b, invert.outputs["Matrix"], _vector(b, hx, hy, None, 8), depth=9)

    # Choppy waves move the surface sideways: the rest point p under the hull point q solves
    # p + D(p) = q, found by p <- q - D(p) (it contracts while the surface does not fold).
    zin = b.node("GeometryNodeRepeatInput", depth=11)
    zout = b.node("GeometryNodeRepeatOutput", depth=30)
    zin.pair_with_output(zout)
    zout.repeat_items.clear()
    zout.repeat_items.new("GEOMETRY", "Points")
    b.link((greater(chop, 0.0) * float(ITERATIONS)).socket, zin.inputs["Iterations"])
    b.link(points.outputs["Points"], zin.inputs["Points"])
    px, py = _position(b, 12)
    d = _wave_sum(b, table, count, px, py, t, chop, ("Dx", "Dy"), depth=14)
    step = b.node("GeometryNodeSetPosition", depth=28)
    b.link(zin.outputs["Points"], step.inputs["Geometry"])
    b.link(_vector(b, tx - d["Dx"], ty - d["Dy"], None, 27), step.inputs["Position"])
    b.link(step.outputs["Geometry"], zout.inputs["Points"])
    rest = zout.outputs["Points"]

    px, py = _position(b, 31)
    h = _wave_sum(b, table, count, px, py, t, chop, ("H",), depth=33)["H"]
    _, _, z = _transform(b, to_self, _vector(b, tx, ty, h, 45), depth=46)
    weighted = z * lowpass_weight(k, samples)
    heights = []
    for j in range(len(HULL_POINTS)):
        stat = b.node("GeometryNodeAttributeStatistic", depth=50, data_type="FLOAT", domain="POINT")
        b.link(rest, stat.inputs["Geometry"])
        b.link(equal(i, float(j)).socket, stat.inputs["Selection"])
        b.link(weighted.socket, stat.inputs["Attribute"])
        heights.append(S(b, stat.outputs["Sum"]))
    bow, stern, port, starboard = heights
    heave = (bow + stern + port + starboard) * 0.25 - S(b, gin.outputs["Draft"])
    pitch = expr.atan2(bow - stern, length)
    roll = expr.atan2(port - starboard, beam)

    # Transform Geometry rotates about the origin before it translates: the hull tilts about its
    # waterline point, then lifts, in one pass over its vertices.
    move = b.node("GeometryNodeTransform", depth=60)
    b.link(gin.outputs["Geometry"], move.inputs["Geometry"])
    b.link(_vector(b, pitch, roll, None, 59), move.inputs["Rotation"])
    b.link(_vector(b, None, None, heave, 59), move.inputs["Translation"])
    gout = b.node("NodeGroupOutput", depth=62)
    b.link(move.outputs["Geometry"], gout.inputs["Geometry"])
    b.link(heave.socket, gout.inputs["Heave"])
    b.link(pitch.socket, gout.inputs["Pitch"])
    b.link(roll.socket, gout.inputs["Roll"])
