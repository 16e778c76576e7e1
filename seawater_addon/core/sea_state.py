# SPDX-License-Identifier: GPL-3.0-or-later
"""What the sea state sets that the artist does not: the automatic foam threshold, the share of
the slopes the detail map carries, and the automatic roughness. Pure numpy, no bpy.

**Slopes (Eq. 6).** Cox and Munk (1954) measured the total mean-square slope of a clean sea,
0.003 + 5.12e-3 U12.5. The shader's slopes come from three places: the geometry's waves
(sum (k A)^2 / 2), the detail map's band (int k^2 S domega from the shortest geometry wave to the
map's pixel Nyquist) and Beckmann's m^2, the slopes of the waves neither holds (Bruneton, Neyret
and Holzschuch 2010). The automatic m^2 is what Cox and Munk's total leaves once the geometry and
map are counted. At low winds the saturation range alpha/2 k^-3 (alpha = 8.1e-3) gives the short
waves more slope than Cox and Munk found (real spectra lower it there, Elfouhaily et al. 1997),
so the map's slopes are scaled down to fit the total instead of overshooting it.

**Foam.** Monahan and O'Muircheartaigh (1980) measured the whitecap fraction W = 3.84e-6 U10^3.41.
The automatic threshold is the Jacobian level below which the sea's own foam, as the node tree
computes it (node_groups.waves.foam_*, lingering foam included), covers W of the surface, found
on a sample of the sea: the grid's waves set how far the Jacobian swings, so the threshold moves
with the grid and the cover does not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..node_library import node_groups
from . import spectra as S
from . import waves as W
from .detail_layers import LAYERS
from .params import SeaParams

M2_MIN = 4e-4  # the smallest automatic Beckmann m^2 (m = 0.02): the highlight never becomes a point
FOAM_SAMPLES = 64  # per side of the sample grid the automatic foam threshold is solved on
FOAM_INSTANTS = (0.0, 7.3, 13.9, 21.1)  # seconds: instants sampled (not multiples of a wave period)


def geometry_slope_variance(waves: W.WaveSet, spacing: float = 0.0, interpolated: bool = True) -> float:
    """Mean-square slope the geometry's shading normals carry: sum (k A)^2 / 2 for exact normals
    (``spacing`` 0: a horizon sea's analytic ones), less on a patch's grid of ``spacing`` metres as
    Blender shades it. A vertex normal, the mean of the Newell normals of its four quads, sees a
    wave of phase steps a = kx d, b = ky d through the central difference and the neighbouring
    rows' average, T_x = sinc(a) cos^2(b / 2) (T_y likewise); normals interpolated across a
    triangle keep (3 + cos a + cos b + cos(a +- b)) / 6 of that variance (either diagonal), for
    ``interpolated``. A wave at the grid's Nyquist keeps none: measured on the evaluated mesh, a
    400 m, 512-vertex patch at 4 m/s holds 0.0051 where sum (k A)^2 / 2 is 0.0092."""
    if spacing <= 0.0:
        return float(np.sum((waves.k * waves.amplitude) ** 2) / 2.0)
    a, b = waves.kx * spacing, waves.ky * spacing
    tx = np.sinc(a / np.pi) * np.cos(b / 2.0) ** 2  # numpy's sinc is sin(pi x) / (pi x)
    ty = np.sinc(b / np.pi) * np.cos(a / 2.0) ** 2
    variance = waves.amplitude**2 / 2.0 * ((waves.kx * tx) ** 2 + (waves.ky * ty) ** 2)
    if interpolated:
        variance = variance * (3.0 + np.cos(a) + np.cos(b) + (np.cos(a - b) + np.cos(a + b)) / 2.0) / 6.0
    return float(np.sum(variance))


def map_band(sea: SeaParams, tile: float, pixels: int):
    """The detail map's wavenumbers: from the shortest geometry wave to the map's pixel Nyquist."""
    return 2.0 * math.pi / sea.shortest_geometry_wavelength, math.pi * pixels / tile


def map_slope_variance(sea: SeaParams, tile: float, pixels: int) -> float:
    """int k^2 S domega over the map's band: the mean-square slope the map's pixels hold."""
    k_lo, k_hi = map_band(sea, tile, pixels)
    w_lo, w_hi = (float(S.omega_of_k(k, sea.depth)) for k in (k_lo, k_hi))
    return S.slope_variance(sea, w_lo, w_hi)


@dataclass(frozen=True)
class Slopes:
    """The mean-square slopes of one sea's surface, by who carries them."""

    total: float  # Cox and Munk's, for the wind
    geometry: float
    map_band: float  # what the detail map's band holds in the spectrum
    strength: float  # the artist's normal map strength (1: the band's own slopes)
    map: float  # what the material draws: strength^2 map_band, scaled down to fit the total
    beckmann: float  # the automatic m^2: what the total leaves

    @property
    def map_gain(self):
        """Scale of the decoded map's slopes before the Normal Map node's strength: the two averaged
        layers halve the variance (sqrt(len(LAYERS)) undoes it), and a map over budget is scaled to fit."""
        drawn = self.strength * self.strength * self.map_band
        fit = 1.0 if drawn <= 0 else math.sqrt(self.map / drawn)
        return math.sqrt(len(LAYERS)) * fit


def split_slopes(total: float, geometry: float, map_band: float, strength: float = 1.0) -> Slopes:
    """Share Cox and Munk's total among geometry, map and Beckmann (see the module)."""
    drawn = min(strength * strength * map_band, max(total - geometry - M2_MIN, 0.0))
    return Slopes(total, geometry, map_band, strength, drawn, max(total - geometry - drawn, M2_MIN))


def slopes(sea: SeaParams, waves: W.WaveSet, tile: float, pixels: int, strength: float = 1.0) -> Slopes:
    total = S.cox_munk_mss(sea.wind_speed)
    geometry = geometry_slope_variance(waves, sea.nyquist_wavelength / 2.0)  # a patch's grid spacing
    return split_slopes(total, geometry, map_slope_variance(sea, tile, pixels), strength)


def foam_threshold(sea: SeaParams, waves: W.WaveSet) -> float:
    """The Jacobian threshold the foam compares with: the artist's, or with ``foam_auto`` the one
    that makes the sea's foam cover Monahan's whitecap fraction (see the module)."""
    if not sea.foam_auto:
        return sea.foam_threshold
    return _auto_foam_threshold(sea, waves)


_FOAM_CACHE: dict = {}


def _auto_foam_threshold(sea: SeaParams, waves: W.WaveSet) -> float:
    key = (sea, waves.amplitude.tobytes(), waves.kx.tobytes(), waves.ky.tobytes())
    if key in _FOAM_CACHE:
        return _FOAM_CACHE[key]
    wf = node_groups.waves
    target = S.monahan_whitecap(sea.wind_speed)
    # A sample a few of the longest waves wide: the Jacobian's spread comes from the short ones.
    xs = np.linspace(0.0, 2.0 * sea.longest_wavelength, FOAM_SAMPLES, endpoint=False) + 0.37
    history = int(wf.foam_history_samples(sea.foam_history, sea.foam_fade))
    jac = []  # per instant: the Jacobian now and at each remembered instant, with its weight
    for t in FOAM_INSTANTS:
        ts = [t] + [float(wf.foam_history_time(t, k, sea.foam_history, sea.foam_fade)) for k in range(1, history + 1)]
        jac.append(
            [W.jacobian(W.evaluate_grid(waves, xs, xs, tk, sea.choppiness, fields=W.JACOBIAN_FIELDS)) for tk in ts]
        )

    def cover(threshold):
        total = 0.0
        for samples in jac:
            foam = wf.foam_amount(samples[0], threshold, sea.foam_softness)
            for k, j in enumerate(samples[1:], start=1):
                foam = wf.foam_remembered(foam, wf.foam_amount(j, threshold, sea.foam_softness), k, sea.foam_history)
            total += float(np.mean(foam))
        return total / len(jac)

    lowest = min(float(np.min(s)) for samples in jac for s in samples)
    lo, hi = lowest - sea.foam_softness, 1.0  # no foam at lo; at hi, foam wherever the surface is compressed
    if target <= 0.0 or cover(hi) <= target:
        result = lo if target <= 0.0 else hi
    else:
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if cover(mid) < target else (lo, mid)
        result = 0.5 * (lo + hi)
    if len(_FOAM_CACHE) > 64:
        _FOAM_CACHE.clear()
    _FOAM_CACHE[key] = result
    return result
