# SPDX-License-Identifier: GPL-3.0-or-later
"""The sea material's far waves (node_groups.far_waves): the waves its horizon sea's geometry
fades out, drawn as normals where they are still pixels long.

The block sits in a frame of its own: one "SeaWater Far Waves" group node per three waves, fed
the pixel's rest position (from the sea's UVs), the simulation time (a driver, as the detail
map's scroll) and what the sea's geometry stored for it. It tilts the surface's normal (Far
Slope) and takes what it draws out of the roughness (Slope Variance), so the mean-square slope
stays the sea's. A patch, whose geometry carries every wave, gets no block.
"""

from __future__ import annotations

import math

import numpy as np

from ...core import waves as W
from ...core.params import SeaParams
from ...node_library import node_groups
from .node_build import new_node

FRAME = "SeaWater Far Waves"
TRIO = "SeaWater Far Trio {}"
FAR = "seawater_far_waves"  # on a sea material: it draws far waves (materials made before do not)
_FAR_WAVES = node_groups.far_waves
expr = node_groups.expr


def mark(material):
    """Let ``material`` draw far waves from its next derive."""
    material[FAR] = True


def remove(material, group, lost):
    """Stop ``material`` drawing far waves: its lost slope goes to the roughness whole again."""
    material.pop(FAR, None)
    _remove(material.node_tree)
    material.node_tree.links.new(lost, group.inputs["Slope Variance"])


def derive(material, sea: SeaParams, group, lost, time_driver):
    """Build, rebuild or update the block for ``sea``; ``group`` is the surface node, ``lost`` the
    output socket of the geometry's lost slope, ``time_driver(socket, index, per_second)`` drives
    a socket with the simulation time."""
    nt = material.node_tree
    waves = W.make_waves_cached(sea)
    pick = _FAR_WAVES.chosen(waves.amplitude, waves.kx, waves.ky) if sea.extent == "HORIZON" else np.zeros(0, int)
    trios = math.ceil(len(pick) / 3)
    if _trio_count(nt) != trios or (trios and nt.nodes[FRAME].get("size") != sea.size):
        _remove(nt)
        if trios:
            _build(nt, sea, trios, group, lost)
        else:
            nt.links.new(lost, group.inputs["Slope Variance"])
    constants = _FAR_WAVES.trio_constants(
        *(getattr(waves, c)[pick] for c in ("amplitude", "kx", "ky", "omega", "phase"))
    )
    for i, values in enumerate(_FAR_WAVES.trios(constants)):
        node = nt.nodes[TRIO.format(i)]
        for name, three in values.items():
            node.inputs[name].default_value = tuple(float(v) for v in three)
    if trios:
        socket = nt.nodes[FRAME + " Time"].outputs["Value"]
        socket.driver_remove("default_value")
        time_driver(socket, -1, 1.0)


def _trio_count(nt):
    return sum(1 for n in nt.nodes if n.name.startswith(TRIO.format("")))


def _remove(nt):
    frame = nt.nodes.get(FRAME)
    if frame is None:
        return
    for node in [n for n in nt.nodes if n.parent == frame]:
        nt.nodes.remove(node)
    nt.nodes.remove(frame)


def _build(nt, sea, trios, group, lost):
    frame = new_node(nt, "NodeFrame")
    frame.name = frame.label = FRAME
    frame["size"] = sea.size
    before = set(nt.nodes)
    b = expr.Builder(nt, x0=-2600.0)
    S = expr.Sock
    uv = b.node("ShaderNodeUVMap", uv_map=node_groups.sea.UV_MAP)
    sep = b.node("ShaderNodeSeparateXYZ", depth=1)
    b.link(uv.outputs["UV"], sep.inputs["Vector"])
    # The rest position: (uv - 1/2) size (node_groups.sea's UVs).
    pixel = {a: expr.splat(expr.muladd(S(b, sep.outputs[a]), sea.size, -0.5 * sea.size)) for a in "XY"}
    clock = b.node("ShaderNodeValue")
    clock.name = clock.label = FRAME + " Time"
    pixel["Time"] = expr.splat(S(b, clock.outputs["Value"]))
    far = b.node("ShaderNodeAttribute", attribute_name=node_groups.sea.ATTR_FAR)
    pixel["Inverse Spacing"] = expr.splat(S(b, far.outputs["Alpha"]))
    parts = b.node("ShaderNodeSeparateXYZ", depth=1)
    b.link(far.outputs["Color"], parts.inputs["Vector"])
    for name, axis in (("Stretch X", "X"), ("Stretch Y", "Y"), ("Inverse Footprint Squared", "Z")):
        pixel[name] = expr.splat(S(b, parts.outputs[axis]))
    total = None
    for i in range(trios):
        t = b.node("ShaderNodeGroup", depth=4 + i)
        t.node_tree = _FAR_WAVES.ensure()
        t.name = t.label = TRIO.format(i)
        for name in _FAR_WAVES.PIXEL_INPUTS:
            b.link(pixel[name].socket, t.inputs[name])
        if total is not None:
            b.link(total, t.inputs["Sum"])
        total = t.outputs["Sum"]
    out = b.node("ShaderNodeSeparateXYZ", depth=4 + trios)
    b.link(total, out.inputs["Vector"])
    slope = expr.combine(S(b, out.outputs["X"]), S(b, out.outputs["Y"]), 0.0)
    world = b.node(
        "ShaderNodeVectorTransform", depth=6 + trios, vector_type="VECTOR", convert_from="OBJECT", convert_to="WORLD"
    )
    b.link(slope.socket, world.inputs["Vector"])
    b.link(world.outputs["Vector"], group.inputs["Far Slope"])
    rough = S(b, lost) - S(b, out.outputs["Z"])  # what is drawn leaves the roughness
    b.link(rough.socket, group.inputs["Slope Variance"])
    for node in set(nt.nodes) - before:
        node.parent = frame
