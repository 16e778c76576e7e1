# SPDX-License-Identifier: GPL-3.0-or-later
"""Caustics on a flat sea floor, from the same height field (pure numpy).

Sun rays are refracted through the surface by Snell's law (node_groups.optics.refract, the
shader's own formula), followed to a floor ``depth`` metres below the mean surface and their
flux accumulated into a tileable image of one tile (the sea must tile: its waves lie on the
lattice 2 pi (m, n) / size, so the floor pattern repeats with the same period).

Each surface sample stands for the patch of rest area dx0 dy0 around it. The sun's flux through
that patch is E (L . A) with A = dP/dx0 x dP/dy0 dx0 dy0 the patch's area vector, times the
transmitted fraction 1 - F (Schlick, Eq. 4); the flux lands where the refracted ray meets the
floor and is splatted bilinearly (wrapping at the tile's edges). The image holds intensity
relative to the sun's irradiance on a horizontal plane, E L_z: a flat sea gives the constant
1 - F(L_z), and the mean of any sea equals the transmitted fraction of the flux.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import DTypeLike

from ..node_library import node_groups
from .params import ParameterError
from .waves import WaveSet, area_vectors, evaluate_grid_interleaved

optics = node_groups.optics
_FIELDS = ("dx", "dy", "height", "gx", "gy", "jxx", "jyy", "jxy")


def caustics(
    waves: WaveSet,
    tile: float,
    t: float,
    sun_dir,
    depth: float,
    size: int = 512,
    chop: float = 0.0,
    ior: float = 1.333,
    oversample: int = 1,
):
    """Floor intensity (size, size) float32 for one time, rows along +y from y = -tile/2.

    ``sun_dir`` points towards the sun (z > 0). ``oversample`` surface samples per texel and axis.
    """
    L = np.asarray(sun_dir, np.float64)
    L = L / np.linalg.norm(L)
    if L[2] <= 0:
        raise ParameterError(f"sun: the sun must be above the horizon for caustics, got direction {list(L)}")
    if not (depth > 0 and np.isfinite(depth)):
        raise ParameterError(f"depth: expected a number > 0 metres, got {depth!r}")
    if not 8 <= size <= 8192:
        raise ParameterError(f"size: expected an integer 8..8192, got {size!r}")
    # float32 throughout: the image is float32, and half the memory traffic is half the time
    P, A = _surface(waves, tile, t, chop, size * oversample, np.float32)
    Nrm = A / np.linalg.norm(A, axis=-1, keepdims=True)
    L = L.astype(np.float32)
    T, tir = optics.refract(-L, Nrm, 1.0, ior)
    cos_i = np.clip(optics.dot(Nrm, L), 0.0, 1.0)
    F, _ = optics.fresnel(cos_i, 1.0, ior)
    flux = (1.0 - F) * np.maximum(optics.dot(A, L), 0.0) * (1.0 - tir)  # per unit rest area, per E
    s = (P[:, 2] + depth) / np.maximum(-T[:, 2], 1e-6)
    hit_x = P[:, 0] + s * T[:, 0]
    hit_y = P[:, 1] + s * T[:, 1]
    # Splat into texels (wrapping): texel (i, j) covers x in [-tile/2 + i tile/size, ...).
    u = (hit_x + tile / 2) / tile * size - 0.5
    v = (hit_y + tile / 2) / tile * size - 0.5
    i0, j0 = np.floor(u), np.floor(v)
    fu, fv = u - i0, v - j0
    i0, j0 = i0.astype(np.int32) % size, j0.astype(np.int32) % size
    i1, j1 = (i0 + 1) % size, (j0 + 1) % size
    acc = np.zeros(size * size)
    for jj, wv in ((j0, 1 - fv), (j1, fv)):
        row, fw = jj * size, flux * wv
        for ii, wu in ((i0, 1 - fu), (i1, fu)):
            acc += np.bincount(row + ii, weights=fw * wu, minlength=size * size)
    # Each sample carries flux for rest area (tile/n)^2; each texel has area (tile/size)^2.
    intensity = acc * (1.0 / oversample) ** 2 / L[2]
    return intensity.reshape(size, size).astype(np.float32)


def _surface(waves: WaveSet, tile, t, chop, n, dtype: DTypeLike = np.float64):
    """Displaced points P and area vectors A (per unit rest area) on an n x n open lattice."""
    xs = -tile / 2 + (np.arange(n) + 0.5) * tile / n  # the tile's period, no duplicated edge
    f = evaluate_grid_interleaved(waves, xs, xs, t, chop, _FIELDS, dtype)
    fields = {name: f[:, :, c].ravel() for c, name in enumerate(_FIELDS)}
    X, Y = np.meshgrid(xs.astype(dtype), xs.astype(dtype), indexing="ij")
    P = np.stack([X.ravel() + fields["dx"], Y.ravel() + fields["dy"], fields["height"]], -1)
    return P, area_vectors(fields)
