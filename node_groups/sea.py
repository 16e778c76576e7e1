# SPDX-License-Identifier: GPL-3.0-or-later
"""The Geometry Nodes sea: a grid displaced by the wave table of its object (Eq. 1).

The object's own mesh is the wave table: one vertex per wave, with float attributes
``amplitude``, ``kx``, ``ky``, ``omega`` and ``phase``. The group builds the grid, sums
:func:`node_groups.waves.wave_factors` over the table in a repeat zone and displaces the
grid by (Dx, Dy, H), animated by the Scene Time node, so the saved file plays and renders
with Blender alone. Needs bpy (only when called).
"""

from __future__ import annotations

from . import expr, waves
from .expr import greater
from .groups import ensure_tree

NAME = "SeaWater Sea"
VERSION = 3  # 2: foam remembers breaking crests (Foam Fade, Foam History)
# 3: a pure-height branch for choppiness 0; a Bake node before the output (seawater.bake_sea)
WAVE_COLUMNS = ("amplitude", "kx", "ky", "omega", "phase")
ACCUMULATED = ("H", "Dx", "Dy", "Jxx", "Jyy", "Jxy")
TERMS = ("H", "Dx", "Dy", "Gx", "Gy", "Jxx", "Jyy", "Jxy")  # the order of waves.wave_factors

# Attributes the shader reads.
ATTR_HEIGHT = "seawater_height"
ATTR_FOAM = "seawater_foam"
ATTR_JACOBIAN = "seawater_jacobian"
UV_MAP = "UVMap"

INPUTS = (
    ("Wave Table", "GEOMETRY", None),
    ("Size", "FLOAT", 200.0),
    ("Resolution", "INT", 256),
    ("Choppiness", "FLOAT", 0.0),
    ("Time Scale", "FLOAT", 1.0),
    ("Time Offset", "FLOAT", 0.0),
    ("Loop Period", "FLOAT", 0.0),
    ("Foam Threshold", "FLOAT", 0.6),
    ("Foam Softness", "FLOAT", 0.3),
    ("Foam Fade", "FLOAT", 0.0),
    ("Foam History", "INT", 6),
    ("Material", "MATERIAL", None),
)
OUTPUTS = (("Geometry", "GEOMETRY"),)


def ensure():
    """The sea node group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "GeometryNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def _build(tree):
    b = expr.Builder(tree)
    S = expr.Sock
    gin = b.node("NodeGroupInput", depth=0)

    def inp(name):
        return S(b, gin.outputs[name])

    grid = b.node("GeometryNodeMeshGrid", depth=1)
    for axis in ("X", "Y"):
        b.link(gin.outputs["Size"], grid.inputs[f"Size {axis}"])
        b.link(gin.outputs["Resolution"], grid.inputs[f"Vertices {axis}"])
    pos = b.node("GeometryNodeInputPosition", depth=1)
    sep = b.node("ShaderNodeSeparateXYZ", depth=2)
    b.link(pos.outputs["Position"], sep.inputs["Vector"])
    x, y = S(b, sep.outputs["X"]), S(b, sep.outputs["Y"])

    # UV = rest position / size + 1/2, the grid's own UVs: read from the point positions it
    # costs a gather per corner, a third of evaluating the grid's "UV Map" field there.
    inv = 1.0 / inp("Size")
    scale = b.node("ShaderNodeCombineXYZ", depth=3)
    b.link(inv.socket, scale.inputs["X"])
    b.link(inv.socket, scale.inputs["Y"])
    uv_vec = b.node("ShaderNodeVectorMath", depth=4, operation="MULTIPLY_ADD")
    b.link(pos.outputs["Position"], expr.input_socket(uv_vec, "Vector"))
    b.link(scale.outputs["Vector"], expr.input_socket(uv_vec, "Vector_001"))
    expr.input_socket(uv_vec, "Vector_002").default_value = (0.5, 0.5, 0.0)
    uv = b.node("GeometryNodeStoreNamedAttribute", depth=5, data_type="FLOAT2", domain="CORNER")
    uv.inputs["Name"].default_value = UV_MAP
    b.link(grid.outputs["Mesh"], uv.inputs["Geometry"])
    b.link(uv_vec.outputs["Vector"], uv.inputs["Value"])

    clock = b.node("GeometryNodeInputSceneTime", depth=1)
    seconds = S(b, clock.outputs["Seconds"])
    t = waves.wrap_time(seconds * inp("Time Scale") + inp("Time Offset"), inp("Loop Period"))

    count = b.node("GeometryNodeAttributeDomainSize", depth=1, component="MESH")
    b.link(gin.outputs["Wave Table"], count.inputs["Geometry"])
    waves_count = count.outputs["Point Count"]
    chop = inp("Choppiness")
    threshold, softness = inp("Foam Threshold"), inp("Foam Softness")

    # The choppy sea sums six terms per wave; the paper's pure height field (choppiness 0)
    # needs only H, and its Jacobian is 1 everywhere. A Switch on a single value evaluates
    # only the branch it picks, so the default sea pays for one term per wave, not six.
    acc = _wave_sum(b, gin, waves_count, x, y, t, chop, ACCUMULATED, depth=4)
    J = waves.jacobian(acc["Jxx"], acc["Jyy"], acc["Jxy"])
    choppy = _displace(
        b,
        uv.outputs["Geometry"],
        (acc["Dx"], acc["Dy"], acc["H"]),
        J,
        _remembered_foam(b, gin, inp, waves_count, x, y, t, chop, J),
        depth=14,
    )
    flat = _wave_sum(b, gin, waves_count, x, y, t, chop, ("H",), depth=30)
    one = S(b, b.node("ShaderNodeValue", depth=30).outputs["Value"])
    one.socket.node.outputs["Value"].default_value = 1.0
    pure = _displace(
        b, uv.outputs["Geometry"], (None, None, flat["H"]), one, waves.foam_amount(one, threshold, softness), depth=40
    )
    switch = b.node("GeometryNodeSwitch", depth=50, input_type="GEOMETRY")
    b.link(greater(chop, 0.0).socket, switch.inputs["Switch"])
    b.link(pure, switch.inputs["False"])
    b.link(choppy, switch.inputs["True"])

    smooth = b.node("GeometryNodeSetShadeSmooth", depth=51)
    b.link(switch.outputs["Output"], smooth.inputs["Geometry"])
    material = b.node("GeometryNodeSetMaterial", depth=52)
    b.link(smooth.outputs["Geometry"], material.inputs["Geometry"])
    b.link(gin.outputs["Material"], material.inputs["Material"])
    # A bake stores the finished sea per frame (seawater.bake_sea); unbaked it passes through.
    bake = b.node("GeometryNodeBake", depth=53)
    bake.bake_items.new("GEOMETRY", "Geometry")
    b.link(material.outputs["Geometry"], bake.inputs["Geometry"])
    gout = b.node("NodeGroupOutput", depth=54)
    b.link(bake.outputs["Geometry"], gout.inputs["Geometry"])
    return tree


def _displace(b, geometry, offset, J, foam, depth):
    """Capture (Dx, Dy, H), the Jacobian and the foam once at the rest positions (one
    evaluation of the wave sum, shared cos/sin terms), store what the shader reads and move
    the grid. A None offset component is 0. Returns the geometry socket."""
    vec = b.node("ShaderNodeCombineXYZ", depth=depth - 1)
    for axis, term in zip(("X", "Y", "Z"), offset, strict=True):
        if term is not None:
            b.link(term.socket, vec.inputs[axis])
    cap = b.node("GeometryNodeCaptureAttribute", depth=depth, domain="POINT")
    cap.capture_items.new("VECTOR", "Offset")
    cap.capture_items.new("FLOAT", "Jacobian")
    cap.capture_items.new("FLOAT", "Foam")
    b.link(geometry, cap.inputs["Geometry"])
    b.link(vec.outputs["Vector"], cap.inputs["Offset"])
    b.link(J.socket, cap.inputs["Jacobian"])
    b.link(foam.socket, cap.inputs["Foam"])
    off = cap.outputs["Offset"]
    height = b.node("ShaderNodeSeparateXYZ", depth=depth + 1)
    b.link(off, height.inputs["Vector"])
    geo = cap.outputs["Geometry"]
    values = (
        (ATTR_HEIGHT, height.outputs["Z"]),
        (ATTR_JACOBIAN, cap.outputs["Jacobian"]),
        (ATTR_FOAM, cap.outputs["Foam"]),
    )
    for i, (name, value) in enumerate(values):
        store = b.node("GeometryNodeStoreNamedAttribute", depth=depth + 2 + i, data_type="FLOAT", domain="POINT")
        store.inputs["Name"].default_value = name
        b.link(geo, store.inputs["Geometry"])
        b.link(value, store.inputs["Value"])
        geo = store.outputs["Geometry"]
    setpos = b.node("GeometryNodeSetPosition", depth=depth + 5)
    b.link(geo, setpos.inputs["Geometry"])
    b.link(off, setpos.inputs["Offset"])
    return setpos.outputs["Geometry"]


def _wave_sum(b, gin, count, x, y, t, chop, names, depth):
    """Sums of the named wave terms (of waves.wave_factors) over the wave table: a repeat zone."""
    S = expr.Sock
    zin = b.node("GeometryNodeRepeatInput", depth=depth)
    zout = b.node("GeometryNodeRepeatOutput", depth=depth + 8)
    zin.pair_with_output(zout)
    for name in names:
        zout.repeat_items.new("FLOAT", name)
    b.link(count, zin.inputs["Iterations"])
    for name in names:
        zin.inputs[name].default_value = 0.0
    column = {}
    for name in WAVE_COLUMNS:
        attr = b.node("GeometryNodeInputNamedAttribute", depth=depth + 1, data_type="FLOAT")
        attr.inputs["Name"].default_value = name
        sample = b.node("GeometryNodeSampleIndex", depth=depth + 2, data_type="FLOAT", domain="POINT")
        b.link(gin.outputs["Wave Table"], sample.inputs["Geometry"])
        b.link(attr.outputs["Attribute"], sample.inputs["Value"])
        b.link(zin.outputs["Iteration"], sample.inputs["Index"])
        column[name] = S(b, sample.outputs["Value"])
    amp, kx, ky, omega, phase = (column[c] for c in WAVE_COLUMNS)
    factors = dict(zip(TERMS, waves.wave_factors(x, y, t, amp, kx, ky, omega, phase, chop), strict=True))
    for name in names:
        b.link(waves.accumulate(S(b, zin.outputs[name]), factors[name]).socket, zout.inputs[name])
    return {name: S(b, zout.outputs[name]) for name in names}


def _remembered_foam(b, gin, inp, count, x, y, t, chop, J):
    """Foam now, or the most a past instant left, faded (waves.foam_remembered): an outer repeat
    zone over the history instants around an inner one over the waves."""
    S = expr.Sock
    threshold, softness = inp("Foam Threshold"), inp("Foam Softness")
    history, fade = inp("Foam History"), inp("Foam Fade")
    zin = b.node("GeometryNodeRepeatInput", depth=14)
    zout = b.node("GeometryNodeRepeatOutput", depth=26)
    zin.pair_with_output(zout)
    zout.repeat_items.new("FLOAT", "Foam")
    b.link(waves.foam_history_samples(history, fade).socket, zin.inputs["Iterations"])
    b.link(waves.foam_amount(J, threshold, softness).socket, zin.inputs["Foam"])
    k = S(b, zin.outputs["Iteration"]) + 1.0
    tk = waves.foam_history_time(t, k, history, fade)
    past = _wave_sum(b, gin, count, x, y, tk, chop, ("Jxx", "Jyy", "Jxy"), depth=16)
    amount_k = waves.foam_amount(waves.jacobian(past["Jxx"], past["Jyy"], past["Jxy"]), threshold, softness)
    b.link(waves.foam_remembered(S(b, zin.outputs["Foam"]), amount_k, k, history).socket, zout.inputs["Foam"])
    return S(b, zout.outputs["Foam"])
