# SPDX-License-Identifier: GPL-3.0-or-later
"""Ocean wave spectra, dispersion and the measured sea-state laws they are checked against.

Pure numpy, no bpy, and no import of the settings: a spectrum reads a sea's fields by name
(``spectrum``, ``wind_speed``, ``fetch``, ``gamma``, ``sigma``, ``depth``, ``swell_*``), so
``core.params`` can derive the automatic band from here.

Units are SI. Spectra are one-sided frequency spectra S(omega) in m^2 s: the variance of the
surface is m0 = int S domega and the significant wave height Hs = 4 sqrt(m0) (the spectral H_m0,
Holthuijsen, "Waves in Oceanic and Coastal Waters", 2007, section 4.2).

**Wind.** A sea's ``wind_speed`` is U10, the wind 10 m above the sea, as weather services and
JONSWAP (Hasselmann et al. 1973) give it. Pierson and Moskowitz (1964) measured at 19.5 m and
Cox and Munk (1954) at 12.5 m: :func:`wind_at` converts along the neutral log profile
U(z) = U10 (1 + sqrt(C_D)/kappa ln(z / 10)), C_D = 1.3e-3 (Large and Pond 1981), kappa = 0.4.
"""

from __future__ import annotations

import math
from functools import lru_cache
from types import SimpleNamespace

import numpy as np

from .numerics import trapezoid

G = 9.80665  # standard gravity, m/s^2
PM_ALPHA = 8.1e-3  # Phillips' constant as used by Pierson & Moskowitz (1964)
PM_BETA = 0.74
KARMAN = 0.4
DRAG_10 = 1.3e-3  # neutral drag coefficient at 10 m (Large & Pond 1981, moderate winds)
BREAKING = 0.78  # depth-limited breaking: H <= 0.78 d (McCowan 1894)
LOW_CUT_SHARE = 0.005  # the automatic band leaves out at most this share of the variance below it
SWELL_BAND = (0.75, 1.5)  # a swell's components span these multiples of its peak frequency
SWELL_GAMMA = 3.3


def wind_at(u10, height):
    """The wind ``height`` metres above the sea from U10 (neutral log profile, see the module)."""
    return u10 * (1.0 + math.sqrt(DRAG_10) / KARMAN * math.log(height / 10.0))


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


def pierson_moskowitz(omega, u19_5):
    """Pierson & Moskowitz (1964), wind at 19.5 m: alpha g^2 w^-5 exp(-beta (w0/w)^4), w0 = g/U19.5."""
    omega = np.asarray(omega, np.float64)
    if u19_5 <= 0:
        return np.zeros_like(omega)
    w0 = G / u19_5
    return PM_ALPHA * G**2 / omega**5 * np.exp(-PM_BETA * (w0 / omega) ** 4)


def developed_fetch(u10):
    """The fetch beyond which a sea stops growing: where JONSWAP's peak reaches the fully developed
    one of Pierson and Moskowitz, omega_p = 0.877 g / U19.5 (about g F / U10^2 = 1.9e4)."""
    wp_pm = 0.877 * G / wind_at(u10, 19.5)
    return (22.0 / wp_pm) ** 3 * G * G / u10


def jonswap_peak(u10, fetch):
    """JONSWAP's peak frequency, omega_p = 22 (g^2 / (U10 F))^(1/3) (Hasselmann et al. 1973),
    with the fetch no longer than a fully developed sea's."""
    return 22.0 * (G * G / (u10 * min(fetch, developed_fetch(u10)))) ** (1.0 / 3.0)


def jonswap(omega, u10, fetch, gamma=3.3, sigma=0.0):
    """Hasselmann et al. (1973) with the fetch laws of alpha and the peak frequency (wind U10);
    a fetch longer than a fully developed sea's (developed_fetch) counts as that one."""
    omega = np.asarray(omega, np.float64)
    if u10 <= 0:
        return np.zeros_like(omega)
    alpha = 0.076 * (u10**2 / (min(fetch, developed_fetch(u10)) * G)) ** 0.22
    return _jonswap_shape(omega, jonswap_peak(u10, fetch), alpha, gamma, sigma)


def _jonswap_shape(omega, wp, alpha, gamma, sigma):
    sig = np.full_like(omega, sigma) if sigma > 0 else np.where(omega <= wp, 0.07, 0.09)
    r = np.exp(-((omega - wp) ** 2) / (2.0 * sig**2 * wp**2))
    return alpha * G**2 / omega**5 * np.exp(-1.25 * (wp / omega) ** 4) * gamma**r


def phillips(omega, wind_speed, depth):
    """Phillips' saturation range F(k) = alpha/2 k^-3 exp(-1/(k L)^2), L = U^2/g, as S(omega).

    The exp(-1/(kL)^2) cut-off is Tessendorf's (2001); alpha is Phillips' constant, so in
    deep water the tail equals the Pierson-Moskowitz one. Written in k, it already holds the
    finite-depth k^-3 range that the Kitaigorodskii factor gives the frequency spectra.
    """
    omega = np.asarray(omega, np.float64)
    if wind_speed <= 0:
        return np.zeros_like(omega)
    k = k_of_omega(omega, depth)
    L = wind_speed**2 / G
    F = 0.5 * PM_ALPHA * k**-3 * np.exp(-1.0 / (k * L) ** 2)
    return F / group_velocity(k, depth)  # S(omega) = F(k) dk/domega


def kitaigorodskii(omega, depth):
    """The TMA depth factor Phi(omega_h), omega_h = omega sqrt(d/g) (Bouws et al. 1985, after
    Kitaigorodskii, Krasitskii and Zaslavskii 1975): 1 in deep water, omega_h^2 / 2 in the shallows."""
    wh = np.asarray(omega, np.float64) * math.sqrt(depth / G)
    return np.where(wh <= 1.0, 0.5 * wh * wh, np.where(wh < 2.0, 1.0 - 0.5 * (2.0 - wh) ** 2, 1.0))


def spectrum(sea, omega):
    """The wind sea's spectrum; in finite depth the frequency spectra become TMA spectra."""
    if sea.spectrum == "PHILLIPS":
        return phillips(omega, sea.wind_speed, sea.depth)
    if sea.spectrum == "PIERSON_MOSKOWITZ":
        s = pierson_moskowitz(omega, wind_at(sea.wind_speed, 19.5))
    else:
        s = jonswap(omega, sea.wind_speed, sea.fetch, sea.gamma, sea.sigma)
    return s * kitaigorodskii(omega, sea.depth)


def swell_peak(sea):
    return 2.0 * math.pi / sea.swell_period


def swell_spectrum(sea, omega):
    """A swell: a JONSWAP shape (gamma 3.3) at 2 pi / swell_period scaled so that its band
    (SWELL_BAND) holds Hs = swell_height."""
    omega = np.asarray(omega, np.float64)
    wp = swell_peak(sea)
    w = np.geomspace(wp * SWELL_BAND[0], wp * SWELL_BAND[1], 513)
    unit = trapezoid(_jonswap_shape(w, wp, 1.0, SWELL_GAMMA, 0.0), w)
    scale = (sea.swell_height / 4.0) ** 2 / unit
    return _jonswap_shape(omega, wp, scale, SWELL_GAMMA, 0.0)


# --------------------------------------------------------------------------------------
# Integrals of a spectrum


def variance(spectrum_fn, w_lo, w_hi, n=4096):
    """m0 between two angular frequencies."""
    w = np.geomspace(w_lo, w_hi, n)
    return float(trapezoid(spectrum_fn(w), w))


def total_variance(sea):
    """m0 of the whole wind-sea spectrum (its tail above 500 omega_p is below 1e-10 of it)."""
    wp = peak_frequency(sea)
    return variance(lambda w: spectrum(sea, w), wp / 50.0, wp * 500.0, 8192)


def significant_height(m0):
    return 4.0 * math.sqrt(max(m0, 0.0))


def slope_variance(sea, w_lo, w_hi, n=2048):
    """Mean-square slope of the wind sea's waves between two frequencies: int k^2 S domega."""
    if w_hi <= w_lo:
        return 0.0
    w = np.geomspace(w_lo, w_hi, n)
    k = k_of_omega(w, sea.depth)
    return float(trapezoid(k * k * spectrum(sea, w), w))


def peak_frequency(sea):
    """Where the wind sea's S(omega) peaks, found numerically (depth included)."""
    return _peak(sea.spectrum, sea.wind_speed, sea.fetch, sea.gamma, sea.sigma, sea.depth)


def peak_period(sea):
    """Tp of the whole sea: the wind sea's or, where its spectral density peaks higher, the swell's."""
    wind = peak_frequency(sea) if sea.wind_speed > 0 else math.nan
    if sea.swell_height <= 0:
        return 2.0 * math.pi / wind
    swell = swell_peak(sea)
    if math.isfinite(wind) and spectrum(sea, wind) > swell_spectrum(sea, swell):
        return 2.0 * math.pi / wind
    return 2.0 * math.pi / swell


def auto_max_wavelength(sea):
    """The longest wave of the automatic band: the one below which the wind sea holds only
    LOW_CUT_SHARE of its variance (about 2 peak wavelengths for Pierson-Moskowitz); None without wind."""
    return _auto_max_wavelength(sea.spectrum, sea.wind_speed, sea.fetch, sea.gamma, sea.sigma, sea.depth)


def _fields(spectrum_, wind_speed, fetch, gamma, sigma, depth):
    """The wind-sea fields as an object again (the caches key on the plain values)."""
    return SimpleNamespace(
        spectrum=spectrum_, wind_speed=wind_speed, fetch=fetch, gamma=gamma, sigma=sigma, depth=depth
    )


@lru_cache(maxsize=256)
def _peak(*key):
    sea = _fields(*key)
    if sea.wind_speed <= 0:
        return math.nan
    w = np.geomspace(1e-3, 1e3, 6001)
    s = spectrum(sea, w)
    i = int(np.argmax(s))
    w = np.geomspace(w[max(i - 1, 0)], w[min(i + 1, len(w) - 1)], 2001)  # refine around it
    return float(w[np.argmax(spectrum(sea, w))])


@lru_cache(maxsize=256)
def _auto_max_wavelength(*key):
    sea = _fields(*key)
    wp = _peak(*key)
    if not math.isfinite(wp):
        return None
    w = np.geomspace(wp / 50.0, wp * 500.0, 8192)
    s = spectrum(sea, w)
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * np.diff(w))])
    w_lo = float(np.interp(LOW_CUT_SHARE * cum[-1], cum, w))
    return float(2.0 * math.pi / k_of_omega(w_lo, sea.depth))


# --------------------------------------------------------------------------------------
# Measured laws the sea states are checked against (and the automatic settings come from)


def pm_fully_developed_hs(u10):
    """Pierson and Moskowitz (1964): Hs = 0.21 U19.5^2 / g for a fully developed sea."""
    return 0.21 * wind_at(u10, 19.5) ** 2 / G


def fetch_limited_hs(u10, fetch):
    """The JONSWAP fetch law g Hs / U10^2 = 1.6e-3 (g F / U10^2)^0.5 (Hasselmann et al. 1973;
    as in the Shore Protection Manual, 1984)."""
    return 1.6e-3 * math.sqrt(G * fetch / u10**2) * u10**2 / G


def cox_munk_mss(u10):
    """Cox and Munk (1954), clean surface: total mean-square slope 0.003 + 5.12e-3 U12.5."""
    return 0.003 + 5.12e-3 * wind_at(u10, 12.5)


def monahan_whitecap(u10):
    """Monahan and O'Muircheartaigh (1980): whitecap fraction W = 3.84e-6 U10^3.41."""
    return min(3.84e-6 * max(u10, 0.0) ** 3.41, 1.0)


# Beaufort numbers 0..12 by their upper wind speed U10, m/s (WMO, Manual on Codes).
BEAUFORT_TOPS = (0.5, 1.5, 3.3, 5.4, 7.9, 10.7, 13.8, 17.1, 20.7, 24.4, 28.4, 32.6, math.inf)


def beaufort(u10):
    return next(n for n, top in enumerate(BEAUFORT_TOPS) if u10 <= top)


# WMO sea state code 3700: (code, name, upper Hs in metres).
WMO_SEA_STATES = (
    (0, "calm (glassy)", 0.0),
    (1, "calm (rippled)", 0.1),
    (2, "smooth", 0.5),
    (3, "slight", 1.25),
    (4, "moderate", 2.5),
    (5, "rough", 4.0),
    (6, "very rough", 6.0),
    (7, "high", 9.0),
    (8, "very high", 14.0),
    (9, "phenomenal", math.inf),
)


def wmo_sea_state(hs):
    """(code, name) of the WMO sea state a significant wave height falls in."""
    for code, name, top in WMO_SEA_STATES:
        if hs <= top:
            return code, name
    raise ValueError(f"hs: expected a finite height, got {hs!r}")
