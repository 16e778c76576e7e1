# SPDX-License-Identifier: GPL-3.0-or-later
"""Far waves: the waves a horizon sea's geometry fades out, drawn as shading normals.

Where a level's vertices are too far apart for a wave (node_groups.lod.wave_fade carries w of
it), the shader draws the rest of it, (1 - w), as a per-pixel normal, for as long as the wave is
at least PIXELS_LO pixels long on screen; below that, its slopes are the roughness's. That is
the middle stage of Bruneton, Neyret and Holzschuch (2010): geometry, then normals, then BRDF,
for the same waves, so a wave keeps its phase and direction from the geometry into the normals
and nothing changes but how it is drawn.

A wave's length on screen is taken along its own direction: at a grazing view the sea is
foreshortened towards the camera, so the footprint along a unit wave direction u is
sqrt(f^2 + (u . q)^2), f the pixel's width across the view and q = (dx, dy) f / h the stretch
along the horizontal direction (dx, dy) from the camera h above the water.

The shader takes waves three at a time, as vectors (one Vector Math node serves three waves), in
the "SeaWater Far Waves" group; the sea material chains one group node per trio and sets each
node's wave constants (:func:`trio_constants`). Each formula here is one source for the nodes
and for numpy (node_groups.expr).
"""

from __future__ import annotations

import math

import numpy as np

from . import expr
from .expr import Sock, combine, dot, maximum, vmuladd, vsin, vsmoothstep
from .groups import ensure_tree
from .lod import FADE_HI, FADE_LO, slope_variance

NAME = "SeaWater Far Waves"
VERSION = 1
PIXELS_LO, PIXELS_HI = 4.0, 8.0  # a wave enters the normals between 4 and 8 pixels per wavelength
TRIOS_MAX = 11  # the shader draws at most 33 waves, the steepest (the rest stay in the roughness)
PATCH_INVERSE_SPACING = 1e6  # a patch's geometry carries every wave whole: the shader draws none

# The per-pixel inputs (vectors: the same float in all three components) and the trio's constants.
PIXEL_INPUTS = ("X", "Y", "Time", "Inverse Spacing", "Inverse Footprint Squared", "Stretch X", "Stretch Y")
CONSTANTS = (
    "Kx",
    "Ky",
    "Phase Rate",  # -omega
    "Phase",
    "Fade Min",  # FADE_LO / wavelength: the inverse spacing where the geometry lets the wave go
    "Fade Max",  # FADE_HI / wavelength: where it carries all of it
    "Direction X",
    "Direction Y",
    "Wavelength Squared",
    "Slope X",  # -kx A: dH/dx = Slope X sin(theta)
    "Slope Y",
    "Variance",  # A^2 |k|^2 / 2, the wave's mean-square slope
)
INPUTS = tuple((n, "VECTOR", (0.0, 0.0, 0.0)) for n in ("Sum", *PIXEL_INPUTS, *CONSTANTS))
OUTPUTS = (("Sum", "VECTOR"),)


def trio_constants(amp, kx, ky, omega, phase):
    """Per-wave constants of CONSTANTS, each an array of the waves' values (numpy only)."""
    amp, kx, ky, omega, phase = (np.asarray(a, np.float64) for a in (amp, kx, ky, omega, phase))
    k = np.hypot(kx, ky)
    wavelength = 2.0 * math.pi / k
    return {
        "Kx": kx,
        "Ky": ky,
        "Phase Rate": -omega,
        "Phase": phase,
        "Fade Min": FADE_LO / wavelength,
        "Fade Max": FADE_HI / wavelength,
        "Direction X": kx / k,
        "Direction Y": ky / k,
        "Wavelength Squared": wavelength * wavelength,
        "Slope X": -kx * amp,
        "Slope Y": -ky * amp,
        "Variance": slope_variance(amp, kx, ky),
    }


_PADDING = {"Fade Min": 1.0, "Fade Max": 2.0, "Wavelength Squared": 1.0}  # non-empty smoothstep ranges


def trios(constants):
    """The constants of :func:`trio_constants` cut into trios: a list of {name: 3 values}; the
    last trio, if short, is padded with waves of no slope and no variance."""
    count = len(constants["Kx"])
    out = []
    for i in range(0, count, 3):
        trio_values = {}
        for name, values in constants.items():
            three = np.full(3, _PADDING.get(name, 0.0))
            part = values[i : i + 3]
            three[: len(part)] = part
            trio_values[name] = three
        out.append(trio_values)
    return out


def draw(pixels, constants):
    """numpy: (dH/dx, dH/dy, mean-square slope added) the shader draws, summed over every trio
    of ``constants``, at points whose PIXEL_INPUTS are the arrays ``pixels`` (one float each)."""
    p = {name: np.repeat(np.asarray(v, np.float64)[..., None], 3, axis=-1) for name, v in pixels.items()}
    total = [0.0, 0.0, 0.0]
    for c in trios(constants):
        total = [t + part for t, part in zip(total, trio(p, c), strict=True)]
    return tuple(total)


def chosen(amp, kx, ky):
    """Indices of the waves the shader draws: all, or the TRIOS_MAX * 3 steepest."""
    variance = slope_variance(np.asarray(amp, np.float64), np.asarray(kx, np.float64), np.asarray(ky, np.float64))
    keep = np.argsort(-variance, kind="stable")[: TRIOS_MAX * 3]
    return np.sort(keep)


def pixel(dx, dy, footprint, height):
    """What the geometry stores for the shader at a point (dx, dy) from a camera ``height`` above
    the water, whose pixel is ``footprint`` metres wide there: q = (dx, dy) f / h, how much longer
    the pixel is along the horizontal direction from the camera, and 1 / f^2."""
    f = maximum(footprint, 1e-6)
    return dx * f / height, dy * f / height, 1.0 / (f * f)


def trio(p, c):
    """(dH/dx, dH/dy, mean-square slope added) of what the shader draws of three waves at a
    pixel: ``p`` the per-pixel inputs of PIXEL_INPUTS, ``c`` the constants of CONSTANTS.

    The geometry carries w of a wave (lod.wave_fade, in its inverse-spacing form), the shader
    (1 - w) p of it, p the wave's fade below PIXELS_HI pixels along its direction."""
    theta = vmuladd(p["X"], c["Kx"], vmuladd(p["Y"], c["Ky"], vmuladd(p["Time"], c["Phase Rate"], c["Phase"])))
    w = vsmoothstep(c["Fade Min"], c["Fade Max"], p["Inverse Spacing"])
    along = vmuladd(p["Stretch X"], c["Direction X"], p["Stretch Y"] * c["Direction Y"])
    inverse = p["Inverse Footprint Squared"]  # 0 where nothing was stored: the shader draws nothing
    one = _ones(w)
    pixels2 = c["Wavelength Squared"] * inverse / vmuladd(along * along, inverse, one)
    drawn = (one - w) * vsmoothstep(_splat3(PIXELS_LO**2), _splat3(PIXELS_HI**2), pixels2)
    a = drawn * vsin(theta)
    # The drawn part adds to the geometry's in phase: the normals carry (w + drawn)^2 of the
    # wave's variance where the geometry alone carried w^2.
    return dot(a, c["Slope X"]), dot(a, c["Slope Y"]), dot(drawn * (w + w + drawn), c["Variance"])


def _splat3(x):
    return np.array([x, x, x], np.float64)


def _ones(v):
    return _splat3(1.0) if isinstance(v, Sock) else np.ones_like(v)


def ensure():
    """The trio group, built on first use or rebuilt in place when older."""
    return ensure_tree(NAME, "ShaderNodeTree", VERSION, INPUTS, OUTPUTS, _build)


def _build(tree):
    b = expr.Builder(tree)
    gin = b.node("NodeGroupInput", depth=0)
    p = {n: Sock(b, gin.outputs[n], vector=True) for n in PIXEL_INPUTS}
    c = {n: Sock(b, gin.outputs[n], vector=True) for n in CONSTANTS}
    gx, gy, variance = trio(p, c)
    total = Sock(b, gin.outputs["Sum"], vector=True) + combine(gx, gy, variance)
    gout = b.node("NodeGroupOutput", depth=b.depth(total) + 1)
    b.link(total.socket, gout.inputs["Sum"])
