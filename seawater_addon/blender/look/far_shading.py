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
    made = []

    def node(idname, x, y, **props):
        n = new_node(nt, idname)
        for k, v in props.items():
            setattr(n, k, v)
        n.location = (-2600 + 180 * x, -900 - 160 * y)
        made.append(n)
        return n

    def splat(socket, y):
        comb = node("ShaderNodeCombineXYZ", 2, y)
        for axis in "XYZ":
            nt.links.new(socket, comb.inputs[axis])
        return comb.outputs["Vector"]

    uv = node("ShaderNodeUVMap", 0, 0, uv_map=node_groups.sea.UV_MAP)
    sep = node("ShaderNodeSeparateXYZ", 1, 0)
    nt.links.new(uv.outputs["UV"], sep.inputs["Vector"])
    pixel = {}
    for y, axis in enumerate("XY"):  # the rest position: (uv - 1/2) size (node_groups.sea's UVs)
        rest = node("ShaderNodeMath", 1.5, y, operation="MULTIPLY_ADD")
        nt.links.new(sep.outputs[axis], rest.inputs[0])
        rest.inputs[1].default_value = sea.size
        rest.inputs[2].default_value = -0.5 * sea.size
        pixel[axis] = splat(rest.outputs["Value"], y)
    clock = node("ShaderNodeValue", 1, 2)
    clock.name = clock.label = FRAME + " Time"
    pixel["Time"] = splat(clock.outputs["Value"], 2)
    far = node("ShaderNodeAttribute", 0, 4, attribute_name=node_groups.sea.ATTR_FAR)
    pixel["Inverse Spacing"] = splat(far.outputs["Alpha"], 3)
    parts = node("ShaderNodeSeparateXYZ", 1, 4)
    nt.links.new(far.outputs["Color"], parts.inputs["Vector"])
    for y, (name, axis) in enumerate((("Stretch X", "X"), ("Stretch Y", "Y"), ("Inverse Footprint Squared", "Z"))):
        pixel[name] = splat(parts.outputs[axis], 4 + y)
    total = None
    for i in range(trios):
        t = node("ShaderNodeGroup", 3 + i, 0)
        t.node_tree = _FAR_WAVES.ensure()
        t.name = t.label = TRIO.format(i)
        for name in _FAR_WAVES.PIXEL_INPUTS:
            nt.links.new(pixel[name], t.inputs[name])
        if total is not None:
            nt.links.new(total, t.inputs["Sum"])
        total = t.outputs["Sum"]
    out = node("ShaderNodeSeparateXYZ", 3 + trios, 0)
    nt.links.new(total, out.inputs["Vector"])
    slope = node("ShaderNodeCombineXYZ", 4 + trios, 0)
    for axis in "XY":
        nt.links.new(out.outputs[axis], slope.inputs[axis])
    world = node(
        "ShaderNodeVectorTransform", 5 + trios, 0, vector_type="VECTOR", convert_from="OBJECT", convert_to="WORLD"
    )
    nt.links.new(slope.outputs["Vector"], world.inputs["Vector"])
    nt.links.new(world.outputs["Vector"], group.inputs["Far Slope"])
    rough = node("ShaderNodeMath", 5 + trios, 1, operation="SUBTRACT")  # what is drawn leaves the roughness
    nt.links.new(lost, rough.inputs[0])
    nt.links.new(out.outputs["Z"], rough.inputs[1])
    nt.links.new(rough.outputs["Value"], group.inputs["Slope Variance"])
    for n in made:
        n.parent = frame
