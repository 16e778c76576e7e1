# SPDX-License-Identifier: GPL-3.0-or-later
"""Deterministic wave sets drawn from a sea's spectra, and the numpy reference of the height field.

Pure numpy: no bpy. Units are SI (metres, seconds, radians). The spectra, dispersion and the
measured laws they follow are in core.spectra.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import DTypeLike

from ..node_library import node_groups
from . import spectra as S
from .numerics import trapezoid
from .params import SeaParams

waves_formula = node_groups.waves


def band(params: SeaParams):
    """Angular-frequency band of the geometry: from the longest wavelength down to the
    shortest one the grid can hold (shorter waves would alias; the detail normal map
    carries them instead, as the paper argues)."""
    k_lo = 2.0 * np.pi / params.longest_wavelength
    k_hi = 2.0 * np.pi / params.shortest_geometry_wavelength
    return float(S.omega_of_k(k_lo, params.depth)), float(S.omega_of_k(k_hi, params.depth))


def spectral_hs(params: SeaParams, w_lo=None, w_hi=None):
    """Hs = 4 sqrt(m0) of the wind sea between two frequencies (the sea's band by default)."""
    if w_lo is None or w_hi is None:
        w_lo, w_hi = band(params)
    return S.significant_height(S.variance(lambda w: S.spectrum(params, w), w_lo, w_hi))


def band_warning(params: SeaParams, limit=0.9):
    """What a band that leaves out more than 1 - ``limit`` of the wind sea's variance below its
    longest wave says, or None (the waves shorter than the band are the detail map's, by design)."""
    if params.wind_speed <= 0:
        return None
    total = S.total_variance(params)
    below = S.variance(lambda w: S.spectrum(params, w), S.peak_frequency(params) / 50.0, band(params)[0])
    if below <= (1.0 - limit) * total:
        return None
    return (
        f"max_wavelength: waves longer than {params.longest_wavelength:g} m are left out, "
        f"{below / total:.0%} of the spectrum's energy: raise it, or 0 for automatic"
    )


# --------------------------------------------------------------------------------------
# Wave sets


@dataclass(frozen=True)
class WaveSet:
    """K directional components: H = sum A cos(kx x + ky y - omega t + phase)."""

    amplitude: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    omega: np.ndarray
    phase: np.ndarray

    def __len__(self):
        return len(self.amplitude)

    @property
    def k(self):
        return np.hypot(self.kx, self.ky)

    def significant_height(self):
        """Hs = 4 sqrt(sum A^2 / 2): the variance of a sum of independent sinusoids."""
        return 4.0 * np.sqrt(np.sum(self.amplitude**2) / 2.0)

    def table(self):
        """The columns stored on the sea object, float32 as Blender keeps them."""
        return {
            "amplitude": self.amplitude,
            "kx": self.kx,
            "ky": self.ky,
            "omega": self.omega,
            "phase": self.phase,
        }


def _direction_samples(rng, n, spreading, mean):
    """Directions from D(theta) ~ cos^2s((theta - mean)/2) by inverse CDF (Longuet-Higgins 1963)."""
    th = np.linspace(-np.pi, np.pi, 4097)
    pdf = np.cos(th / 2.0) ** (2.0 * spreading)
    cdf = np.concatenate([[0.0], np.cumsum(0.5 * (pdf[1:] + pdf[:-1]) * np.diff(th))])
    cdf /= cdf[-1]
    # Stratified in probability so K directions cover the distribution evenly.
    u = (rng.permutation(n) + rng.random(n)) / n
    return mean + np.interp(u, cdf, th)


def _components(rng, K, spectrum_fn, w_lo, w_hi, spreading, direction_deg, depth):
    """K components of one spectrum over [w_lo, w_hi]: bands of equal log width, each carrying its
    band's energy (A = sqrt(2 int S)), a frequency jittered inside the band, a direction from the
    spreading function and a uniform phase."""
    edges = np.geomspace(w_lo, w_hi, K + 1)
    energy = np.empty(K)
    for i in range(K):  # K <= 256 bands, each a small quadrature: not a per-vertex loop
        w = np.linspace(edges[i], edges[i + 1], 33)
        energy[i] = trapezoid(spectrum_fn(w), w)
    amplitude = np.sqrt(2.0 * np.maximum(energy, 0.0))
    omega = np.exp(np.log(edges[:-1]) + rng.random(K) * np.diff(np.log(edges)))
    theta = _direction_samples(rng, K, spreading, np.radians(direction_deg))
    phase = rng.uniform(0.0, 2.0 * np.pi, K)
    return amplitude, omega, theta, phase, S.k_of_omega(omega, depth)


def make_waves(params: SeaParams) -> WaveSet:
    """Draw the wave components of a sea deterministically from its seed and spectra.

    ``waves`` components span the wind sea's band [omega(2pi/longest), omega(2pi/shortest)], and
    with a swell ``swell_waves`` more span SWELL_BAND about its peak (_components). In finite depth
    the amplitudes are scaled, where needed, so that no crest-to-trough height (at most 2 sum A)
    exceeds the breaking height 0.78 d. Tiling snaps the wave vector to the lattice 2pi(m, n)/size;
    looping rounds omega to a multiple of 2pi/loop_period (both then move slightly off the
    dispersion relation, by at most half a lattice step).
    """
    rng = np.random.default_rng(params.seed)
    parts = [
        _components(
            rng,
            params.waves,
            lambda w: S.spectrum(params, w),
            *band(params),
            params.spreading,
            params.wind_direction,
            params.depth,
        )
    ]
    if params.swell_height > 0:
        wp = S.swell_peak(params)
        parts.append(
            _components(
                rng,
                params.swell_waves,
                lambda w: S.swell_spectrum(params, w),
                wp * S.SWELL_BAND[0],
                wp * S.SWELL_BAND[1],
                params.swell_spreading,
                params.swell_direction,
                params.depth,
            )
        )
    amplitude, omega, theta, phase, k = (np.concatenate(c) for c in zip(*parts, strict=True))
    highest = 2.0 * np.sum(amplitude)
    if highest > S.BREAKING * params.depth:
        amplitude = amplitude * (S.BREAKING * params.depth / highest)
    kx, ky = k * np.cos(theta), k * np.sin(theta)
    if params.tile:
        step = 2.0 * np.pi / params.size
        m, n = np.round(kx / step), np.round(ky / step)
        zero = (m == 0) & (n == 0)
        m[zero] = np.sign(np.cos(theta[zero])) + (np.cos(theta[zero]) == 0)
        kx, ky = m * step, n * step
        omega = S.omega_of_k(np.hypot(kx, ky), params.depth)
    if params.loop_period > 0:
        step = 2.0 * np.pi / params.loop_period
        omega = np.maximum(np.round(omega / step), 1.0) * step
    return WaveSet(amplitude, kx, ky, omega, phase)


_CACHE: dict = {}


def make_waves_cached(params: SeaParams) -> WaveSet:
    """make_waves memoised on the (frozen, hashable) settings: per-frame callers reuse it."""
    ws = _CACHE.get(params)
    if ws is None:
        if len(_CACHE) > 64:
            _CACHE.clear()
        ws = _CACHE[params] = make_waves(params)
    return ws


# --------------------------------------------------------------------------------------
# Evaluation

FIELDS = ("height", "dx", "dy", "gx", "gy", "jxx", "jyy", "jxy")


def sim_time(params: SeaParams, seconds):
    """Scene seconds -> simulation seconds, wrapped to the loop period."""
    t = seconds * params.time_scale + params.time_offset
    return waves_formula.wrap_time(np.float64(t), params.loop_period)


def evaluate_points(waves: WaveSet, x, y, t, chop=0.0, chunk=65536):
    """The direct path: every field of :func:`FIELDS` at arbitrary rest points (x, y).

    Uses the same per-wave formula as the node tree (node_groups.waves.wave_terms).
    """
    x = np.asarray(x, np.float64).ravel()
    y = np.asarray(y, np.float64).ravel()
    out = {f: np.empty_like(x) for f in FIELDS}
    cols = [waves.amplitude, waves.kx, waves.ky, waves.omega, waves.phase]
    for s in range(0, len(x), chunk):
        xs, ys = x[s : s + chunk, None], y[s : s + chunk, None]
        terms = waves_formula.wave_terms(xs, ys, t, *cols, chop)
        for f, term in zip(FIELDS, terms, strict=True):
            out[f][s : s + chunk] = np.sum(term, axis=1)
    return out


_COS_FIELDS = {f for f, trig in zip(FIELDS, waves_formula.TRIG, strict=True) if trig == "cos"}


def _field_weights(waves: WaveSet, chop):
    """Each field's per-wave coefficient: the node tree's own (node_groups.waves.wave_coefficients)."""
    coefs = waves_formula.wave_coefficients(waves.amplitude, waves.kx, waves.ky, chop)
    return {
        f: np.broadcast_to(np.asarray(c, np.float64), waves.amplitude.shape) for f, c in zip(FIELDS, coefs, strict=True)
    }


_X_BASIS: dict = {}


def _x_basis(waves: WaveSet, xs, dtype):
    """cos(kx x) and sin(kx x), (Nx, K), and whether the grid is symmetric about x = 0: they
    do not change with time, so they are cached (one sea's grid at a time)."""
    key = (waves.kx.tobytes(), xs.tobytes(), np.dtype(dtype).str)
    if key not in _X_BASIS:
        _X_BASIS.clear()
        a = np.outer(xs, waves.kx)
        _X_BASIS[key] = (np.cos(a).astype(dtype), np.sin(a).astype(dtype), _symmetric(xs))
    return _X_BASIS[key]


_Y_BASIS: dict = {}


def _y_basis(waves: WaveSet, ys):
    """cos and sin of ky y + phase, (K, Ny) float64 (the layout of the products' right side),
    cached like _x_basis."""
    key = (waves.ky.tobytes(), waves.phase.tobytes(), ys.tobytes())
    if key not in _Y_BASIS:
        _Y_BASIS.clear()
        b0 = np.outer(waves.ky, ys) + waves.phase[:, None]
        _Y_BASIS[key] = (np.cos(b0), np.sin(b0))
    return _Y_BASIS[key]


def _symmetric(xs):
    return len(xs) > 2 and np.allclose(xs, -xs[::-1], rtol=0.0, atol=1e-9 * max(1.0, abs(xs[0])))


def evaluate_grid_interleaved(
    waves: WaveSet, xs, ys, t, chop=0.0, fields=FIELDS, dtype: DTypeLike = np.float64, planar=False
):
    """The fast path on a regular grid: every field from matrix products.

    With a = kx x_i and b = ky y_j + phase - omega t,
        cos(a + b) = [cos a, sin a] . [cos b, -sin b]   and   sin(a + b) = [cos a, sin a] . [sin b, cos b],
    so every field is [cos a | sin a] (Nx, 2K) @ (2K, Ny) and all F of them one product with
    (2K, Ny * F). The result has shape (Nx, Ny, F) in Blender's vertex order (index
    = i_x * Ny + i_y); ``fields = ("dx", "dy", "height")`` gives displacement vectors directly.
    ``planar=True`` gives (Nx, F, Ny) instead: each field's rows contiguous, for element-wise
    work on the fields (foam).

    On a grid symmetric about x = 0 (every sea grid), cos a is even and sin a odd in x, so
    with E = cos a @ B_cos and O = sin a @ B_sin over the rows x >= 0 only, the field is
    E + O there and E - O at -x: half the multiply-adds of the full product.
    """
    xs = np.asarray(xs, np.float64)
    ys = np.asarray(ys, np.float64)
    # b = b0 - omega t with b0 = ky y + phase: the angle-addition formulas leave one cos and
    # one sin per wave per frame instead of two per wave and row.
    cb0, sb0 = _y_basis(waves, ys)
    cw, sw = np.cos(waves.omega * t)[:, None], np.sin(waves.omega * t)[:, None]
    cb, sb = cb0 * cw + sb0 * sw, sb0 * cw - cb0 * sw  # cos b, sin b: (K, Ny)
    w = _field_weights(waves, chop)
    K, F, N = len(waves), len(fields), len(xs)
    B = np.empty((2 * K, F, len(ys)) if planar else (2 * K, len(ys), F), dtype)
    for c, name in enumerate(fields):
        plane = B[:, c, :] if planar else B[:, :, c]
        wk = w[name][:, None]
        top, bottom = (cb, sb) if name in _COS_FIELDS else (sb, cb)
        np.multiply(top, wk, out=plane[:K], casting="same_kind")
        np.multiply(bottom, -wk if name in _COS_FIELDS else wk, out=plane[K:], casting="same_kind")
    shape = (N, F, len(ys)) if planar else (N, len(ys), F)
    B = B.reshape(2 * K, -1)
    ca, sa, symmetric = _x_basis(waves, xs, dtype)
    if not symmetric:
        return (np.concatenate([ca, sa], axis=1) @ B).reshape(shape)
    h = N - N // 2  # rows from the middle (x = 0 when N is odd) to +x
    even = ca[N - h :] @ B[:K]
    odd = sa[N - h :] @ B[K:]
    out = np.empty((N, B.shape[1]), dtype)
    np.add(even, odd, out=out[N - h :])
    np.subtract(even[::-1], odd[::-1], out=out[:h])
    return out.reshape(shape)


def evaluate_grid(waves: WaveSet, xs, ys, t, chop=0.0, dtype: DTypeLike = np.float64, fields=FIELDS):
    """Fields on a regular grid as a dict of (Nx, Ny) arrays (see evaluate_grid_interleaved)."""
    out = evaluate_grid_interleaved(waves, xs, ys, t, chop, fields, dtype)
    return {f: out[:, :, c] for c, f in enumerate(fields)}


def grid_coordinates(size, resolution):
    """Rest coordinates of Blender's grid of ``resolution`` vertices over ``size`` metres."""
    return np.linspace(-size / 2.0, size / 2.0, resolution)


def area_vectors(f):
    """cross(dP/dx0, dP/dy0) of the displaced surface P = (x0 + Dx, y0 + Dy, H): the normal
    scaled by the surface area per unit rest area."""
    tx = np.stack([1.0 + f["jxx"], f["jxy"], f["gx"]], axis=-1)
    ty = np.stack([f["jxy"], 1.0 + f["jyy"], f["gy"]], axis=-1)
    return np.cross(tx, ty)


def surface_normal(f):
    """Unit normal of the displaced surface from the analytic terms."""
    n = area_vectors(f)
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def jacobian(f):
    return waves_formula.jacobian(f["jxx"], f["jyy"], f["jxy"])


JACOBIAN_FIELDS = ("jxx", "jyy", "jxy")


def foam_grid(waves: WaveSet, xs, ys, t, params, threshold, dtype: DTypeLike = np.float64):
    """Foam on a regular grid at time t where the Jacobian is below ``threshold`` (the sea's is
    core.sea_state.foam_threshold), remembering breaking crests for ``params.foam_fade`` s (the
    same formulas as the node tree: node_groups.waves.foam_*)."""
    wf = waves_formula

    def amount(j):
        return wf.foam_amount(wf.jacobian(*j), threshold, params.foam_softness)

    def terms(tk):
        j = evaluate_grid_interleaved(waves, xs, ys, tk, params.choppiness, JACOBIAN_FIELDS, dtype, planar=True)
        return j[:, 0], j[:, 1], j[:, 2]

    foam = amount(terms(t))
    for k in range(1, int(wf.foam_history_samples(params.foam_history, params.foam_fade)) + 1):
        tk = wf.foam_history_time(t, k, params.foam_history, params.foam_fade)
        foam = wf.foam_remembered(foam, amount(terms(tk)), k, params.foam_history)
    return foam


def foam_stateful(amounts, dt, fade):
    """The baked alternative, for reference: foam_n = max(amount_n, foam_(n-1) exp(-dt / fade))
    over a sequence of per-frame amounts (what a simulation cache would store)."""
    out, prev = [], np.zeros_like(amounts[0])
    decay = np.exp(-dt / fade) if fade > 0 else 0.0
    for a in amounts:
        prev = np.maximum(a, prev * decay)
        out.append(prev)
    return out


def surface_at(waves: WaveSet, x, y, t, chop=0.0, iterations=12):
    """The displaced surface above world points (x, y): (height, unit normal), shapes x.shape
    and x.shape + (3,). What a script asks to float a boat.

    With choppy waves the surface point above (x, y) comes from another rest point p,
    with p + D(p) = (x, y); a fixed-point iteration finds it (it contracts while the
    surface does not fold, i.e. wherever the Jacobian stays positive).
    """
    x = np.asarray(x, np.float64)
    y = np.asarray(y, np.float64)
    px, py = x.ravel().copy(), y.ravel().copy()
    if chop != 0.0:
        for _ in range(iterations):
            f = evaluate_points(waves, px, py, t, chop)
            px, py = x.ravel() - f["dx"], y.ravel() - f["dy"]
    f = evaluate_points(waves, px, py, t, chop)
    return f["height"].reshape(x.shape), surface_normal(f).reshape((*x.shape, 3))


def height_at(waves: WaveSet, x, y, t, chop=0.0, iterations=12):
    """Surface height at world points (x, y) (see surface_at)."""
    return surface_at(waves, x, y, t, chop, iterations)[0]


def as_stored(waves: WaveSet) -> WaveSet:
    """The wave set as the sea object stores it (float32 attributes), back in float64."""
    return WaveSet(
        *(np.asarray(getattr(waves, c), np.float32).astype(np.float64) for c in WaveSet.__dataclass_fields__)
    )
