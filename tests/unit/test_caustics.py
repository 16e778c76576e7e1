"""Caustics on the sea floor: uniform under a flat sea, energy conserved, moving with the waves."""

import math

import numpy as np
import pytest

from seawater_addon.core import waves as W
from seawater_addon.core.caustics import caustics
from seawater_addon.core.params import ParameterError, SeaParams

TILE = 32.0


def lattice_wave(m=8, amplitude=0.15, depth=10.0):
    k = 2 * math.pi * m / TILE
    return W.WaveSet(
        np.array([amplitude]),
        np.array([k]),
        np.array([0.0]),
        np.array([math.sqrt(9.80665 * k * math.tanh(k * depth))]),
        np.array([0.0]),
    )


def test_a_flat_sea_gives_uniform_intensity_one_minus_f0():
    flat = W.WaveSet(*(np.zeros(1) for _ in range(5)))
    img = caustics(flat, TILE, 0.0, (0.0, 0.0, 1.0), depth=3.0, size=64)
    # sun overhead: everything but the Schlick F0 = ((1 - 1.333)/(1 + 1.333))^2 goes through
    assert np.allclose(img, 1 - 0.02036, atol=1e-4)


def test_energy_is_conserved():
    ws = W.make_waves(
        SeaParams(
            tile=True,
            size=TILE,
            max_wavelength=TILE,
            min_wavelength=1.0,
            waves=24,
            wind_speed=6.0,
            resolution=256,
            seed=2,
        )
    )
    sun = np.array([0.3, 0.2, 0.93])
    img = caustics(ws, TILE, 1.3, sun, depth=4.0, size=128, chop=0.5)
    assert img.std() > 0.05  # a real caustic pattern
    # Hand-derived: a periodic surface passes the flux of its mean plane (the Jacobian of a periodic
    # displacement averages to 1 and the slopes to 0), less the reflected share, here Schlick's
    # F at the flat surface's cos_i = L_z (the slopes change F by under 0.1%).
    cos_i = sun[2] / np.linalg.norm(sun)
    f0 = ((1.333 - 1.0) / (1.333 + 1.0)) ** 2
    assert img.mean() == pytest.approx(1.0 - (f0 + (1.0 - f0) * (1.0 - cos_i) ** 5), rel=0.01)


def test_a_gentle_wave_focuses_under_its_crests_as_a_lens_does():
    """Hand-derived, paraxial: under h = A cos(k x) a vertical sun ray leaves the surface tilted by
    (1 - 1/n) A k sin(k x) and lands at x_f = x - d (1 - 1/n) A k sin(k x), so the floor's light is
    (1 - F0) / (1 - (d / f) cos(k x)) at x_f, with focal depth f = 1 / ((1 - 1/n) A k^2). Half way to the
    focus, crests give twice the light and troughs two thirds. (Were the sign wrong, the
    troughs would focus.)"""
    amplitude, n = 0.05, 1.333
    ws = lattice_wave(amplitude=amplitude)
    k = ws.k[0]
    focal = 1.0 / ((1.0 - 1.0 / n) * amplitude * k * k)
    size = 256
    img = caustics(ws, TILE, 0.0, (0.0, 0.0, 1.0), depth=0.5 * focal, size=size, oversample=8)
    profile = img.mean(0)  # along x: the wave runs along +x
    x = -TILE / 2 + (np.arange(size) + 0.5) * TILE / size
    t = 1.0 - ((n - 1.0) / (n + 1.0)) ** 2
    fine = np.linspace(-TILE, TILE, 200_001)  # the surface point each floor point's light came from
    source = np.interp(x, fine - 0.5 * np.sin(k * fine) / k, fine)
    want = t / (1.0 - 0.5 * np.cos(k * source))
    assert np.allclose(profile, want, rtol=0.02), np.abs(profile / want - 1).max()
    assert profile[np.cos(k * x) > 0.99].mean() > 2.5 * profile[np.cos(k * x) < -0.99].mean()  # crests focus


def test_the_pattern_moves_with_the_waves():
    ws = lattice_wave()
    # 4 m waves 0.15 m high focus the sun about 10 m down (curvature a k^2, lens factor 1 - 1/n)
    a = caustics(ws, TILE, 0.0, (0, 0, 1), depth=8.0, size=128, oversample=2)
    b = caustics(ws, TILE, 0.5, (0, 0, 1), depth=8.0, size=128, oversample=2)
    assert a.max() > 1.3  # focused light: a bright line under each crest
    # the profile along x shifts by the phase speed times 0.5 s
    pa, pb = a.mean(0), b.mean(0)
    corr = [np.dot(pa, np.roll(pb, -s)) for s in range(128)]
    shift = int(np.argmax(corr)) * TILE / 128
    period = TILE / 8
    speed = ws.omega[0] / ws.k[0]
    assert (shift % period) == pytest.approx((speed * 0.5) % period, abs=TILE / 128 * 1.5)


def test_the_floor_pattern_tiles():
    ws = lattice_wave()
    img = caustics(ws, TILE, 0.2, (0.2, 0.1, 0.97), depth=8.0, size=128)
    seam = np.abs(img[:, 0] - img[:, -1]).mean()
    assert seam <= 1.01 * np.abs(np.diff(img, axis=1)).mean(0).max()  # no worse than any neighbour pair
    assert img.std() > 0.05


def test_bad_caustic_inputs():
    ws = lattice_wave()
    with pytest.raises(ParameterError, match="sun"):
        caustics(ws, TILE, 0.0, (0, 0, -1), depth=2.0)
    with pytest.raises(ParameterError, match="depth"):
        caustics(ws, TILE, 0.0, (0, 0, 1), depth=0.0)
