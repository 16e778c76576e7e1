# SPDX-License-Identifier: GPL-3.0-or-later
"""The "SeaWater Floor" shader group: the colour of a sea floor lit through the water.

    Color = Albedo x Caustics x exp(-a (Water Level - z) / cos theta_t)

Everything that lights a floor under water came down through it, so its albedo carries the
water's absorption on the sun's way down (optics.sun_transmittance, along the refracted sun ray
from the mean surface to the shaded point's world height z); the view's way up is the sea
material's (its volume in Cycles, its surface in EEVEE). The same group serves both engines,
so neither floor is lit as if the water were not there (the sea casts no shadow: it would block
every shadow ray). Caustics (white without them) carry only the focusing of the light.

``Position`` is the floor's own shading point on the floor, or in a sea material the point where
the refracted view ray meets the flat floor ("SeaWater Floor Hit"): EEVEE then shows the floor
without tracing screen-space rays that would leave the frame.
"""

from __future__ import annotations

from . import expr, optics, surface
from .expr import Sock, maximum
from .groups import ensure_tree

NAME = "SeaWater Floor"
VERSION = 1
INPUTS = (
    ("Albedo", "COLOR", (0.62, 0.55, 0.42, 1.0)),
    ("Caustics", "COLOR", (1.0, 1.0, 1.0, 1.0)),
    ("Sun Direction", "VECTOR", (0.0, 0.0, 1.0)),
    ("IOR", "FLOAT", 1.333, 1.0, 4.0),
    ("Absorption", "VECTOR", (0.45, 0.07, 0.03)),
    ("Water Level", "FLOAT", 0.0, -1e6, 1e6),
    ("Position", "VECTOR", (0.0, 0.0, 0.0)),  # the floor point shaded, world space
)
OUTPUTS = (("Color", "COLOR"),)


def ensure():
    """The floor group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "ShaderNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def _build(tree):
    b = expr.Builder(tree)
    gin = b.node("NodeGroupInput", depth=0)

    def inp(name, vector=False):
        return Sock(b, gin.outputs[name], vector=vector)

    z = expr.dot(inp("Position", True), (0.0, 0.0, 1.0))
    depth = maximum(inp("Water Level") - z, 0.0)  # above the water: no absorption
    down = optics.sun_transmittance(inp("Sun Direction", True), depth, inp("IOR"), inp("Absorption", True))
    color = inp("Albedo", True) * inp("Caustics", True) * down
    gout = b.node("NodeGroupOutput", depth=b.depth(color) + 1)
    b.link(color.socket, gout.inputs["Color"])


HIT_NAME = "SeaWater Floor Hit"
HIT_VERSION = 2  # 2: the ray is refracted by the surface's shading normal, the detail map's included
# The IOR stays water's: a driver from the sea material's own IOR would be a dependency cycle, and
# the point moves by 3.5 mm per metre of depth for an IOR 0.01 off (30 degrees from nadir).
HIT_INPUTS = (
    ("IOR", "FLOAT", 1.333, 1.0, 4.0),
    ("Floor Level", "FLOAT", -4.0, -1e6, 1e6),
    # surface.NORMAL_INPUTS, fed as the surface group's are (look/shading.py: link_floor_hit);
    # unlinked, the interpolated normal alone
    ("Normal", "VECTOR", (0.0, 0.0, 0.0)),
    ("Use Normal Map", "FLOAT", 0.0, 0.0, 1.0),
    ("Detail Lost", "FLOAT", 0.0, 0.0, 1.0),
    ("Far Slope", "VECTOR", (0.0, 0.0, 0.0)),
)
HIT_OUTPUTS = (("Position", "VECTOR"),)


def floor_hit(P, T, level):
    """Where the ray from P along T (pointing down) meets the plane z = level."""
    down = maximum(-expr.dot(T, (0.0, 0.0, 1.0)), 1e-3)
    return P + expr.scale(T, maximum(expr.dot(P, (0.0, 0.0, 1.0)) - level, 0.0) / down)


def ensure_hit():
    """The group giving a sea material's refracted view ray's point on a flat floor."""
    return ensure_tree(HIT_NAME, "ShaderNodeTree", HIT_VERSION, HIT_INPUTS, HIT_OUTPUTS, _build_hit)


def _build_hit(tree):
    b = expr.Builder(tree)
    gin = b.node("NodeGroupInput", depth=0)
    geo = b.node("ShaderNodeNewGeometry", depth=0)

    def inp(name, vector=False):
        return Sock(b, gin.outputs[name], vector=vector)

    # The normal Cycles' refraction rays leave by: with the detail map's the floor seen through
    # small waves is broken up as in Cycles (tropical_shallows at 640x360: docs/light-model.md).
    N, _N_geo, V = surface.shading_normal(b, geo, inp)
    T, _tir = optics.refract(expr.scale(V, -1.0), N, 1.0, inp("IOR"))
    hit = floor_hit(Sock(b, geo.outputs["Position"], vector=True), T, inp("Floor Level"))
    gout = b.node("NodeGroupOutput", depth=b.depth(hit) + 1)
    b.link(hit.socket, gout.inputs["Position"])
