# SPDX-License-Identifier: GPL-3.0-or-later
"""The Geometry Nodes sea: a grid displaced by the wave table of its object (Eq. 1).

The object's own mesh is the wave table: one vertex per wave, with float attributes
``amplitude``, ``kx``, ``ky``, ``omega`` and ``phase``. The group builds the grid, sums
:func:`node_groups.waves.wave_terms` over the table in a repeat zone and displaces the
grid by (Dx, Dy, H), animated by the Scene Time node, so the saved file plays and renders
with Blender alone. Needs bpy (only when called).
"""
from __future__ import annotations

from . import expr, waves
from .groups import add_interface, get_or_create_tree

NAME = "SeaWater Sea"
VERSION = 2  # 2: foam remembers breaking crests (Foam Fade, Foam History)
WAVE_COLUMNS = ("amplitude", "kx", "ky", "omega", "phase")
ACCUMULATED = ("H", "Dx", "Dy", "Jxx", "Jyy", "Jxy")
TERMS = ("H", "Dx", "Dy", "Gx", "Gy", "Jxx", "Jyy", "Jxy")  # the order of waves.wave_terms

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
    tree, fresh = get_or_create_tree(NAME, "GeometryNodeTree", VERSION)
    if fresh:
        add_interface(tree, INPUTS, OUTPUTS)
        _build(tree)
    return tree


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
    uv = b.node("GeometryNodeStoreNamedAttribute", depth=2, data_type="FLOAT2", domain="CORNER")
    uv.inputs["Name"].default_value = UV_MAP
    b.link(grid.outputs["Mesh"], uv.inputs["Geometry"])
    b.link(grid.outputs["UV Map"], uv.inputs["Value"])

    pos = b.node("GeometryNodeInputPosition", depth=1)
    sep = b.node("ShaderNodeSeparateXYZ", depth=2)
    b.link(pos.outputs["Position"], sep.inputs["Vector"])
    x, y = S(b, sep.outputs["X"]), S(b, sep.outputs["Y"])

    clock = b.node("GeometryNodeInputSceneTime", depth=1)
    seconds = S(b, clock.outputs["Seconds"])
    t = waves.wrap_time(seconds * inp("Time Scale") + inp("Time Offset"), inp("Loop Period"))

    count = b.node("GeometryNodeAttributeDomainSize", depth=1, component="MESH")
    b.link(gin.outputs["Wave Table"], count.inputs["Geometry"])
    waves_count = count.outputs["Point Count"]
    chop = inp("Choppiness")
    acc = _wave_sum(b, gin, waves_count, x, y, t, chop, ACCUMULATED, depth=4)
    offset = b.node("ShaderNodeCombineXYZ", depth=13)
    for axis, name in (("X", "Dx"), ("Y", "Dy"), ("Z", "H")):
        b.link(acc[name].socket, offset.inputs[axis])
    J = waves.jacobian(acc["Jxx"], acc["Jyy"], acc["Jxy"])
    foam = _remembered_foam(b, gin, inp, waves_count, x, y, t, chop, J)

    # One capture evaluates the whole wave sum once (shared cos/sin terms) at the rest
    # positions; everything downstream reads the captured values.
    cap = b.node("GeometryNodeCaptureAttribute", depth=14, domain="POINT")
    cap.capture_items.new("VECTOR", "Offset")
    cap.capture_items.new("FLOAT", "Jacobian")
    cap.capture_items.new("FLOAT", "Foam")
    b.link(uv.outputs["Geometry"], cap.inputs["Geometry"])
    b.link(offset.outputs["Vector"], cap.inputs["Offset"])
    b.link(J.socket, cap.inputs["Jacobian"])
    b.link(foam.socket, cap.inputs["Foam"])
    off = S(b, cap.outputs["Offset"], vector=True)
    jac = S(b, cap.outputs["Jacobian"])
    foam = S(b, cap.outputs["Foam"])
    height = S(b, b.node("ShaderNodeSeparateXYZ", depth=15).outputs["Z"])
    b.link(off.socket, height.socket.node.inputs["Vector"])

    geo = cap.outputs["Geometry"]
    for depth, (name, value) in enumerate(((ATTR_HEIGHT, height), (ATTR_JACOBIAN, jac), (ATTR_FOAM, foam))):
        store = b.node("GeometryNodeStoreNamedAttribute", depth=16 + depth, data_type="FLOAT", domain="POINT")
        store.inputs["Name"].default_value = name
        b.link(geo, store.inputs["Geometry"])
        b.link(value.socket, store.inputs["Value"])
        geo = store.outputs["Geometry"]
    setpos = b.node("GeometryNodeSetPosition", depth=19)
    b.link(geo, setpos.inputs["Geometry"])
    b.link(off.socket, setpos.inputs["Offset"])
    smooth = b.node("GeometryNodeSetShadeSmooth", depth=20)
    b.link(setpos.outputs["Geometry"], smooth.inputs["Geometry"])
    material = b.node("GeometryNodeSetMaterial", depth=21)
    b.link(smooth.outputs["Geometry"], material.inputs["Geometry"])
    b.link(gin.outputs["Material"], material.inputs["Material"])
    smooth = material
    gout = b.node("NodeGroupOutput", depth=22)
    b.link(smooth.outputs["Geometry"], gout.inputs["Geometry"])
    return tree


def _wave_sum(b, gin, count, x, y, t, chop, names, depth):
    """Sums of the named wave terms (of waves.wave_terms) over the wave table: a repeat zone."""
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
    terms = dict(zip(TERMS, waves.wave_terms(x, y, t, *(column[c] for c in WAVE_COLUMNS), chop)))
    for name in names:
        b.link((terms[name] + S(b, zin.outputs[name])).socket, zout.inputs[name])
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
