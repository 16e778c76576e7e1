# SPDX-License-Identifier: GPL-3.0-or-later
"""The horizon sea's level of detail: nested square levels around the camera (a clipmap).

Level L is a square grid of spacing s_L = s_0 2^L and half-width n s_L, centred on the camera
snapped to the lattice 2 s_L, with the square of level L - 1 cut out of it. Its vertices sit on
the world lattice s_L, so a world point keeps its vertex while the camera moves (no swimming).
Towards its outer edge a level morphs into the next one (CDLOD, Strugar 2009): odd lattice
vertices slide onto their even neighbour, so the outermost vertices of level L lie exactly on
level L + 1's: the seam is watertight with no T-junction left. Waves shorter than a few local
spacings fade out of the geometry; their slope variance goes to the shader's roughness
(Bruneton, Neyret and Holzschuch 2010). The levels reach the horizon of a sea that curves
with the earth, so every view ray below the horizon meets the sea at a finite distance.

Each function is one formula of :mod:`node_groups.expr`: the Geometry Nodes sea builds it and
``seawater_addon.core.lod`` evaluates it in numpy (the panel's clip check, tests).
"""

from __future__ import annotations

from .expr import absolute, ceil, clamp, exp2, floor, log2, maximum, sqrt

EARTH_RADIUS = 6_371_000.0  # metres, the mean radius (IUGG)
MIN_HEIGHT = 1.5  # metres: a camera nearer the water is treated as this high
RING_MIN, RING_MAX = 8, 96  # half-width of a level, in cells (96: ~28k vertices a level)
LEVELS_MAX = 24
REACH = 1.1  # the levels reach this many horizon distances (waves beyond it are hidden by the curve)
MORPH_START = 0.75  # a level morphs over the outer quarter of its half-width
FADE_LO, FADE_HI = 2.0, 4.0  # a wave fades out between 4 and 2 local spacings (2: Nyquist)


def camera_height(z):
    """The height the level of detail and the horizon are reckoned from."""
    return maximum(absolute(z), MIN_HEIGHT)


def ring_cells(detail, pixel_angle):
    """Half-width n of every level in cells, even: a level's innermost cells, n/2 spacings from
    the camera, subtend 2/n radians, ``detail`` pixels of ``pixel_angle`` radians."""
    n = 2.0 / (detail * pixel_angle)
    return clamp(2.0 * floor(n * 0.5 + 0.5), RING_MIN, RING_MAX)


def finest_spacing(height, detail, pixel_angle, min_wavelength):
    """Spacing of level 0: ``detail`` pixels right below the camera, and no finer than a
    quarter of the shortest wave (finer vertices would carry nothing)."""
    return maximum(detail * pixel_angle * height, 0.25 * min_wavelength)


def horizon_distance(height):
    """Distance to the horizon of a spherical earth from ``height`` above the water."""
    return sqrt(height * (2.0 * EARTH_RADIUS + height))


def level_count(height, s0, n):
    """Levels whose last one reaches REACH horizon distances in every direction: level L covers
    at least (n - 1) s_0 2^L around the camera (the camera is within s_L of its centre)."""
    reach = REACH * horizon_distance(height)
    return clamp(ceil(log2(maximum(reach / ((n - 1.0) * s0), 1.0))) + 1.0, 1.0, LEVELS_MAX)


def level_spacing(s0, level):
    return s0 * exp2(level)


def level_center(c, spacing):
    """The camera coordinate c snapped to the lattice of twice the level's spacing, so the level's
    edges lie on the next level's lattice."""
    return center_index(c, spacing) * spacing


def center_index(c, spacing):
    """level_center in lattice steps: an even integer (exact in a float, unlike a quotient)."""
    return 2.0 * floor(c / (2.0 * spacing) + 0.5)


def chebyshev(dx, dy):
    return maximum(absolute(dx), absolute(dy))


def morph(distance, spacing, n):
    """0 inside the level, 1 from (n - 1) spacings (Chebyshev) from the camera, which every
    vertex of the level's outer edge is: there the level has become the next one's lattice."""
    start = MORPH_START * (n - 1.0)
    return clamp((distance / spacing - start) / ((n - 1.0) - start), 0.0, 1.0)


def odd(index):
    """1 for an odd lattice index (a float holding an integer), else 0."""
    return index - 2.0 * floor(index * 0.5)


def local_spacing(distance, s0, n):
    """The vertex spacing at a Chebyshev distance from the camera, continuous across levels: s_L
    at a level's inner edge (n/2 s_L), 2 s_L at its fully morphed outer edge."""
    return maximum(s0, 2.0 * distance / n)


def wave_fade(wavelength, spacing):
    """How much of a wave the geometry carries: 1 from FADE_HI spacings per wavelength, 0 at
    FADE_LO (two vertices per wavelength), smooth between."""
    t = clamp((wavelength / spacing - FADE_LO) / (FADE_HI - FADE_LO), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def lost_slope(amp, kx, ky, fade):
    """Mean-square slope a faded wave no longer puts in the geometry: (1 - w^2) A^2 |k|^2 / 2."""
    return 0.5 * amp * amp * (kx * kx + ky * ky) * (1.0 - fade * fade)


def map_lost(footprint, shortest, longest):
    """The share of the detail map's mean-square slope in waves under 4 pixels of ``footprint``
    metres: its band (``shortest`` to ``longest``) is a saturation range, whose slope variance is
    spread evenly over log k (alpha/2 ln(k2/k1)), so the share lost grows with log(footprint)."""
    octaves = maximum(log2(longest / shortest), 1e-6)
    return clamp(log2(4.0 * footprint / shortest) / octaves, 0.0, 1.0)


def curvature_drop(r2):
    """How far the sea lies below the camera's tangent plane at horizontal distance^2 r2."""
    return r2 / (2.0 * EARTH_RADIUS)
