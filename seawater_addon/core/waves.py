# SPDX-License-Identifier: GPL-3.0-or-later
"""Ocean spectra, deterministic wave sets and the numpy reference of the height field.

Pure numpy: no bpy. Units are SI (metres, seconds, radians). Spectra are one-sided
frequency spectra S(omega) in m^2 s, so the variance of the surface is m0 = int S domega and
the significant wave height is Hs = 4 sqrt(m0) (the spectral definition H_m0; see e.g.
Holthuijsen, "Waves in Oceanic and Coastal Waters", 2007, section 4.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import DTypeLike

from ..node_library import node_groups
from .numerics import trapezoid
from .params import SeaParams

waves_formula = node_groups.waves

G = 9.80665  # standard gravity, m/s^2
PM_ALPHA = 8.1e-3  # Phillips' constant as used by Pierson & Moskowitz (1964)
PM_BETA = 0.74


# --------------------------------------------------------------------------------------
# Dispersion


def omega_of_k(k, depth):
    """Finite-depth dispersion: omega^2 = g k tanh(k d)."""
    k = np.asarray(k, np.float64)
    return np.sqrt(G * k * np.tanh(k * depth))


def k_of_omega(omega, depth):
    """Invert the dispersion relation by Newton's method (deep-water start)."""
    omega = np.asarray(omega, np.float64)
    k = np.maximum(omega * omega / G, 1e-12)
    # Shallow water needs a better start: omega = k sqrt(g d).
    k = np.maximum(k, omega / np.sqrt(G * depth))
    for _ in range(50):
        th = np.tanh(k * depth)
        f = G * k * th - omega * omega
        df = G * th + G * k * depth * (1.0 - th * th)
        step = f / df
        k = np.maximum(k - step, 1e-12)
        if np.all(np.abs(step) <= 1e-14 * k):
            break
    return k


def group_velocity(k, depth):
    k = np.asarray(k, np.float64)
    th = np.tanh(k * depth)
    w = omega_of_k(k, depth)
    return (G * th + G * k * depth * (1.0 - th * th)) / (2.0 * w)


def phase_speed(k, depth):
    """c = omega / k = sqrt(g/k tanh(k d))."""
    k = np.asarray(k, np.float64)
    return np.sqrt(G / k * np.tanh(k * depth))


# --------------------------------------------------------------------------------------
# Spectra S(omega), one-sided, m^2 s


def pierson_moskowitz(omega, wind_speed):
    """Pierson & Moskowitz (1964), wind speed at 19.5 m: alpha g^2 w^-5 exp(-beta (w0/w)^4)."""
    omega = np.asarray(omega, np.float64)
    if wind_speed <= 0:
        return np.zeros_like(omega)
    w0 = G / wind_speed
    return PM_ALPHA * G**2 / omega**5 * np.exp(-PM_BETA * (w0 / omega) ** 4)


def jonswap(omega, wind_speed, fetch, gamma=3.3, sigma=0.0):
    """Hasselmann et al. (1973) with the fetch laws of alpha and the peak frequency."""
    omega = np.asarray(omega, np.float64)
    if wind_speed <= 0:
        return np.zeros_like(omega)
    alpha = 0.076 * (wind_speed**2 / (fetch * G)) ** 0.22
    wp = 22.0 * (G * G / (wind_speed * fetch)) ** (1.0 / 3.0)
    sig = np.full_like(omega, sigma) if sigma > 0 else np.where(omega <= wp, 0.07, 0.09)
    r = np.exp(-((omega - wp) ** 2) / (2.0 * sig**2 * wp**2))
    return alpha * G**2 / omega**5 * np.exp(-1.25 * (wp / omega) ** 4) * gamma**r


def phillips(omega, wind_speed, depth):
    """Phillips' saturation range F(k) = alpha/2 k^-3 exp(-1/(k L)^2), L = U^2/g, as S(omega).

    The exp(-1/(kL)^2) cut-off is Tessendorf's (2001); alpha is Phillips' constant, so in
    deep water the tail equals the Pierson-Moskowitz one.
    """
    omega = np.asarray(omega, np.float64)
    if wind_speed <= 0:
        return np.zeros_like(omega)
    k = k_of_omega(omega, depth)
    L = wind_speed**2 / G
    F = 0.5 * PM_ALPHA * k**-3 * np.exp(-1.0 / (k * L) ** 2)
    return F / group_velocity(k, depth)  # S(omega) = F(k) dk/domega


def spectrum(params: SeaParams, omega):
    if params.spectrum == "PIERSON_MOSKOWITZ":
        return pierson_moskowitz(omega, params.wind_speed)
    if params.spectrum == "JONSWAP":
        return jonswap(omega, params.wind_speed, params.fetch, params.gamma, params.sigma)
    return phillips(omega, params.wind_speed, params.depth)


def spectral_hs(params: SeaParams, w_lo=None, w_hi=None, n=4096):
    """Hs = 4 sqrt(m0) of the spectrum between two frequencies (the sea's band by default)."""
    if w_lo is None or w_hi is None:
        w_lo, w_hi = band(params)
    w = np.geomspace(w_lo, w_hi, n)
    m0 = trapezoid(spectrum(params, w), w)
    return 4.0 * np.sqrt(m0)


def band(params: SeaParams):
    """Angular-frequency band of the geometry: from the longest wavelength down to the
    shortest one the grid can hold (shorter waves would alias; the detail normal map
    carries them instead, as the paper argues)."""
    k_lo = 2.0 * np.pi / params.max_wavelength
    k_hi = 2.0 * np.pi / params.shortest_geometry_wavelength
    return float(omega_of_k(k_lo, params.depth)), float(omega_of_k(k_hi, params.depth))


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


def make_waves(params: SeaParams) -> WaveSet:
    """Draw the K components of a sea deterministically from its seed and spectrum.

    The band [omega(2pi/max_wavelength), omega(2pi/min_wavelength)] is split into K bands of
    equal log width; each component carries its band's energy (A = sqrt(2 int S)), a
    frequency jittered inside the band, a direction from the spreading function and a
    uniform phase. Tiling snaps the wave vector to the lattice 2pi(m, n)/size; looping
    rounds omega to a multiple of 2pi/loop_period (both then move slightly off the
    dispersion relation, by at most half a lattice step).
    """
    rng = np.random.default_rng(params.seed)
    K = params.waves
    w_lo, w_hi = band(params)
    edges = np.geomspace(w_lo, w_hi, K + 1)
    energy = np.empty(K)
    for i in range(K):  # K <= 256 bands, each a small quadrature: not a per-vertex loop
        w = np.linspace(edges[i], edges[i + 1], 33)
        energy[i] = trapezoid(spectrum(params, w), w)
    amplitude = np.sqrt(2.0 * np.maximum(energy, 0.0))
    omega = np.exp(np.log(edges[:-1]) + rng.random(K) * np.diff(np.log(edges)))
    theta = _direction_samples(rng, K, params.spreading, np.radians(params.wind_direction))
    phase = rng.uniform(0.0, 2.0 * np.pi, K)
    k = k_of_omega(omega, params.depth)
    kx, ky = k * np.cos(theta), k * np.sin(theta)
    if params.tile:
        step = 2.0 * np.pi / params.size
        m, n = np.round(kx / step), np.round(ky / step)
        zero = (m == 0) & (n == 0)
        m[zero] = np.sign(np.cos(theta[zero])) + (np.cos(theta[zero]) == 0)
        kx, ky = m * step, n * step
        omega = omega_of_k(np.hypot(kx, ky), params.depth)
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


def foam_grid(waves: WaveSet, xs, ys, t, params, dtype: DTypeLike = np.float64):
    """Foam on a regular grid at time t, remembering breaking crests for ``params.foam_fade`` s
    (the same formulas as the node tree: node_groups.waves.foam_*)."""
    wf = waves_formula

    def amount(j):
        return wf.foam_amount(wf.jacobian(*j), params.foam_threshold, params.foam_softness)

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


def height_at(waves: WaveSet, x, y, t, chop=0.0, iterations=12):
    """Surface height at world points (x, y): what a script asks to float a boat.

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
    return f["height"].reshape(x.shape)


def as_stored(waves: WaveSet) -> WaveSet:
    """The wave set as the sea object stores it (float32 attributes), back in float64."""
    return WaveSet(
        *(np.asarray(getattr(waves, c), np.float32).astype(np.float64) for c in WaveSet.__dataclass_fields__)
    )
