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

import numpy as np

from .expr import (
    absolute,
    ceil,
    clamp,
    combine,
    exp2,
    floor,
    greater,
    log2,
    maximum,
    minimum,
    muladd,
    smoothstep,
    splat,
    sqrt,
    swap_xy,
    vmuladd,
)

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


def bottom_half_width(height, depth):
    """Half-width of the quad that closes the water at ``depth`` under a horizon sea: the levels'
    reach, and as far again as a ray refracted at the critical angle goes sideways on its way
    down (tan 48.6 degrees = 1.13 depths)."""
    return REACH * horizon_distance(height) + 1.2 * depth


def level_spacing(s0, level):
    return s0 * exp2(level)


def center_index(c, spacing):
    """The camera coordinate c snapped to the lattice of twice the level's spacing (so the level's
    edges lie on the next level's lattice), in lattice steps: an even integer, exact in a float."""
    return 2.0 * floor(c / (2.0 * spacing) + 0.5)


def hole_offset(c, spacing):
    """Where the previous level's square sits in a level, in the level's cells (-1, 0 or 1): its
    centre is on the lattice of the level's spacing, the level's own on twice that."""
    return 0.5 * center_index(c, 0.5 * spacing) - center_index(c, spacing)


def strips(n, first, ox, oy):
    """A level as four grids of whole cells, each (x0, y0, columns, rows) in lattice steps from the
    level's centre: the square of half-width n less the previous level's (n/2 cells about the
    hole offset (ox, oy)), the four sharing their edge rows. Level 0 (``first`` 1) is one full
    grid and three empty ones. Built this way, no vertex is made only to be deleted (deleting
    the hole from full squares cost ~30 ms a frame at 263k vertices, measured)."""
    h = 0.5 * n
    rest = 1.0 - first
    side = 2.0 * n + 1.0
    across = 2.0 * h + 1.0
    bottom = (-n, -n, side, first * side + rest * (n - h + oy + 1.0))
    top = (-n, oy + h, side * rest, n - h - oy + 1.0)
    left = (-n, oy - h, (n - h + ox + 1.0) * rest, across)
    right = (ox + h, oy - h, (n - h - ox + 1.0) * rest, across)
    return bottom, top, left, right


def side_normals(lo_x, lo_y, hi_x, hi_y):
    """Inward normals, in the camera's own space (it looks down -z), of the four side planes of a
    perspective view whose frame spans the tangents x / -z from lo_x to hi_x and y / -z from lo_y
    to hi_y (the lens, the sensor fit, the render's aspect and the shift): a point p is in view
    when n . p >= 0 for all four. Not of unit length. Behind the camera no point passes both of a
    pair (x >= -lo_x z and x <= -hi_x z with z > 0), so the four also cut the sea behind it."""
    return ((1.0, 0.0, lo_x), (-1.0, 0.0, -hi_x), (0.0, 1.0, lo_y), (0.0, -1.0, -hi_y))


def behind_margin(spacing, n, reach, forward_z):
    """How far behind the camera's image plane (or a side plane of its view, of unit normal with
    this z) a level keeps its sea, metres: two cells' diagonal
    (a triangle that straddles the plane, and the morph moves a vertex by up to a cell), the
    waves' ``reach`` (how far they can move a point), and the earth's curve, which lowers a far
    point into the view of a camera looking down: at most (n + 1)^2 s^2 / R on a level whose
    points are within (n + 1) s (Chebyshev) of the camera."""
    curve = absolute(forward_z) * (n + 1.0) * (n + 1.0) * spacing * spacing / EARTH_RADIUS
    return 2.0 * 1.4142135623730951 * spacing + reach + curve


def behind_limit(forward, camera, spacing, margin):
    """The image plane's half-plane on a level, in the level's lattice steps from its centre: a
    sea point (i, j) at the water's rest height is in front of the plane less ``margin`` when
    fx i + fy j >= this. ``forward`` is the camera's unit view direction, ``camera`` its position.
    The same holds for any plane through the camera given its unit normal (a side plane)."""
    fx, fy, fz = forward
    cx, cy, cz = camera
    ox = center_index(cx, spacing) * spacing - cx  # the level's centre from the camera, metres
    oy = center_index(cy, spacing) * spacing - cy
    return (fz * cz - margin - fx * ox - fy * oy) / spacing


CULL_EPS = 1e-6  # a view direction this near a lattice axis counts as along it
CULL_FAR = 1e9  # lattice steps: beyond every level's points (a plane this far off keeps them all)


def half_plane(fx, fy, limit, on):
    """The half-plane fx i + fy j >= limit of a level's lattice, set up for clip_box: single values
    per plane and level, as vectors whose x is about columns i and y about rows j. Where ``on`` is
    0 the limit moves CULL_FAR below every point: the plane keeps them all, exactly. A direction
    along an axis (f ~ 0) keeps all or none of the other."""
    gx, gy = (f + greater(CULL_EPS, absolute(f)) * CULL_EPS for f in (fx, fy))
    ux, uy = greater(gx, 0.0), greater(gy, 0.0)
    return {
        "f": combine(fx, fy, 0.0),
        "g": combine(gx, gy, 1.0),
        "limit": splat(limit - (1.0 - on) * CULL_FAR),
        "up": combine(ux, uy, 0.0),
        "down": combine(1.0 - ux, 1.0 - uy, 0.0),
        "below": combine((ux - 1.0) * CULL_FAR, (uy - 1.0) * CULL_FAR, 0.0),
        "above": combine(ux * CULL_FAR, uy * CULL_FAR, 0.0),
    }


def clip_box(lo, hi, plane):
    """The box of lattice points lo..hi (vectors (i, j, 0), inclusive; empty where lo > hi) cut to
    the bounding box of its points in half_plane ``plane``: a column i stays when some point of it
    passes, fx i + max_j fy j >= limit, a row likewise (so each kept row and column reaches the
    half-plane). One Vector Math node serves a column's test and a row's."""
    reach = swap_xy(maximum(plane["f"] * lo, plane["f"] * hi))  # (max_j fy j, max_i fx i)
    t = (plane["limit"] - reach) / plane["g"]  # the bound on i (on j): from below where f > 0
    first = maximum(lo, vmuladd(ceil(t), plane["up"], plane["below"]))
    last = minimum(hi, vmuladd(floor(t), plane["down"], plane["above"]))
    return first, last


def clip_strip(strip, planes):
    """A strip (x0, y0, columns, rows) cut by each half_plane in turn to the bounding box of its
    lattice points inside it. Each box keeps every point of the one before inside its plane, so
    the last keeps every point inside all of them (conservative: not the tightest box of their
    intersection). The kept vertices are the strip's own, so what stays is unchanged."""
    x0, y0, nx, ny = strip
    lo = combine(x0, y0, 0.0)
    hi = combine(x0 + nx - 1.0, y0 + ny - 1.0, 0.0)
    for plane in planes:
        lo, hi = clip_box(lo, hi, plane)
    count = maximum(hi - lo + np.array((1.0, 1.0, 0.0)), np.zeros(3))
    return lo, count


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


def fade_band(spacing):
    """The wavelengths over which a wave fades out of geometry of this spacing: (FADE_LO, FADE_HI)
    spacings. Per vertex, not per wave: the sea computes it once, outside its sum over waves."""
    return FADE_LO * spacing, FADE_HI * spacing


def wave_fade(wavelength, band):
    """How much of a wave the geometry carries: 1 from the band's top (FADE_HI spacings per
    wavelength), 0 at its bottom (FADE_LO: two vertices per wavelength), smooth between."""
    lo, hi = band
    return smoothstep(lo, hi, wavelength)


def level_spacings(s0, spacing, n):
    """The least and the greatest local spacing on the level of this spacing: its inner edge is
    at least (n - 1)/2 cells from the camera (the camera is within a cell of the previous level's
    centre), its outer edge at most n + 1 (within two of its own). Single values per level."""
    return maximum(s0, (n - 1.0) / n * spacing), 2.0 * (n + 1.0) / n * spacing


def carried(wavelength, spacing):
    """1 where geometry of this local spacing carries some of a wave (longer than FADE_LO
    spacings), else 0. Given a level's least spacing it is a single value per wave and level,
    and 0 means the level fades the wave out everywhere: the level skips it."""
    return greater(wavelength, FADE_LO * spacing)


def whole(wavelength, spacing):
    """1 where geometry of at most this local spacing carries a wave at full strength (FADE_HI
    spacings or more per wavelength, where wave_fade is exactly 1), else 0: a level sums such a
    wave without its fade."""
    return 1.0 - greater(FADE_HI * spacing, wavelength)


def slope_variance(amp, kx, ky):
    """A wave's mean-square slope A^2 |k|^2 / 2; faded to w the geometry keeps w^2 of it."""
    return 0.5 * amp * amp * (kx * kx + ky * ky)


def kept_slope(kept, amp, kx, ky, fade):
    """One step of the sum of the mean-square slope the geometry keeps: kept + w^2 A^2 |k|^2 / 2.
    What the fade lost is the waves' whole variance (single values, per wave) less this sum:
    two field operations per wave and vertex instead of four."""
    return muladd(slope_variance(amp, kx, ky), fade * fade, kept)


def map_lost(footprint, shortest, longest):
    """The share of the detail map's mean-square slope in waves under 4 pixels of ``footprint``
    metres: its band (``shortest`` to ``longest``) is a saturation range, whose slope variance is
    spread evenly over log k (alpha/2 ln(k2/k1)), so the share lost grows with log(footprint)."""
    octaves = maximum(log2(longest / shortest), 1e-6)
    return clamp(log2(4.0 * footprint / shortest) / octaves, 0.0, 1.0)


def curvature_drop(r2):
    """How far the sea lies below the camera's tangent plane at horizontal distance^2 r2."""
    return r2 / (2.0 * EARTH_RADIUS)
