# SPDX-License-Identifier: GPL-3.0-or-later
"""Bilinear filtering by hand: four Closest lookups of an image and their weights.

A minified image is read differently by the two engines. Cycles has no mipmaps: each sample
reads the image bilinearly at its own point of the pixel, so over its samples a pixel averages
the reflections of every normal of a detail map under it. EEVEE's GPU lookup reads a mip level,
the normals already averaged, and reflects that one average normal: the slope variance the map
carries is lost there, and the far sea came out darker than Cycles' (docs/light-model.md).

Reading four texels with Closest (no mipmaps in either engine) and blending them here is
Cycles' own Linear lookup, so Cycles draws what it drew before, and EEVEE, whose samples are
jittered over the pixel, converges to the same average. It is also what llvmpipe is fast at: its
filtered lookup of a minified map cost ~15x a frame (docs/architecture.md).

``texel_taps`` gives the four texel centres around a point (image-space UV, the image
``size`` texels a side) and the blend weights; ``bilinear`` blends the four colours read there.
"""

from __future__ import annotations

from .expr import combine, dot, floor, vmix, vmuladd
from .groups import formula

SHADER = "ShaderNodeTree"
TAPS = ("Tap 00", "Tap 10", "Tap 01", "Tap 11")  # (+x, +y) texel offsets from the lower-left one


@formula(
    "SeaWater Texel Taps",
    SHADER,
    inputs=[("Vector", "VECTOR", (0.0, 0.0, 0.0)), ("Size", "FLOAT", 512.0)],
    outputs=[*((t, "VECTOR") for t in TAPS), ("Weights", "VECTOR")],
)
def texel_taps(uv, size):
    """The centres of the four texels whose centres surround ``uv`` and the weights (x, y) of
    the upper neighbours: texel i spans [i, i + 1) / size, its centre is (i + 0.5) / size."""
    p = vmuladd(uv, combine(size, size, 1.0), (-0.5, -0.5, 0.0))  # in texels, from the centres
    low = floor(p)
    weights = p - low
    step = 1.0 / size
    first = vmuladd(low, combine(step, step, 1.0), combine(0.5 * step, 0.5 * step, 0.0))
    return (
        first,
        first + combine(step, 0.0, 0.0),
        first + combine(0.0, step, 0.0),
        first + combine(step, step, 0.0),
        weights,
    )


@formula(
    "SeaWater Bilinear",
    SHADER,
    inputs=[*((t, "VECTOR", (0.0, 0.0, 0.0)) for t in TAPS), ("Weights", "VECTOR", (0.0, 0.0, 0.0))],
    outputs=[("Color", "VECTOR")],
)
def bilinear(c00, c10, c01, c11, weights):
    """The colours read at :func:`texel_taps`' four centres, blended by its weights."""
    wx, wy = dot(weights, (1.0, 0.0, 0.0)), dot(weights, (0.0, 1.0, 0.0))
    return vmix(vmix(c00, c10, wx), vmix(c01, c11, wx), wy)
