"""The far waves the shader draws where a horizon sea's geometry lets them go (node_groups.far_waves):
hand-derived cases, and the height field's own slope by finite differences."""

import math

import numpy as np
import pytest

from node_groups import far_waves as F
from node_groups import lod
from seawater_addon.core import waves as W

# One wave 40 m long, 0.5 m high, 30 degrees from x.
WAVELENGTH, AMP, ANGLE = 40.0, 0.5, math.radians(30.0)
K = 2.0 * math.pi / WAVELENGTH
ONE = W.WaveSet(*(np.array([v]) for v in (AMP, K * math.cos(ANGLE), K * math.sin(ANGLE), 1.1, 0.3)))
VARIANCE = 0.5 * AMP**2 * K**2


def _constants(waves=ONE):
    return F.trio_constants(waves.amplitude, waves.kx, waves.ky, waves.omega, waves.phase)


def _pixels(n, inverse_spacing, footprint, stretch=(0.0, 0.0), seed=0):
    rng = np.random.default_rng(seed)
    return {
        "X": rng.uniform(-500.0, 500.0, n),
        "Y": rng.uniform(-500.0, 500.0, n),
        "Time": np.full(n, 7.25),
        "Inverse Spacing": np.full(n, inverse_spacing),
        "Inverse Footprint Squared": np.full(n, 1.0 / footprint**2),
        "Stretch X": np.full(n, stretch[0]),
        "Stretch Y": np.full(n, stretch[1]),
    }


def test_a_wave_the_geometry_lets_go_is_drawn_whole_with_the_height_field_s_own_slope():
    """Spacing 40 m (the geometry carries none of a 40 m wave: it fades out below 2 spacings),
    the pixel 0.5 m wide (80 pixels per wavelength): the drawn slope is dH/dx, dH/dy of the
    height field, by central differences of core.waves, and the variance added A^2 k^2 / 2."""
    p = _pixels(200, 1.0 / 40.0, 0.5)
    gx, gy, added = F.draw(p, _constants())
    h = 1e-3
    x, y, t = p["X"], p["Y"], 7.25
    height = W.evaluate_points
    want_x = (height(ONE, x + h, y, t)["height"] - height(ONE, x - h, y, t)["height"]) / (2 * h)
    want_y = (height(ONE, x, y + h, t)["height"] - height(ONE, x, y - h, t)["height"]) / (2 * h)
    np.testing.assert_allclose(gx, want_x, atol=1e-6)
    np.testing.assert_allclose(gy, want_y, atol=1e-6)
    np.testing.assert_allclose(added, VARIANCE, rtol=1e-12)


def test_what_the_geometry_keeps_the_shader_does_not_draw_and_between_it_draws_the_rest():
    """Spacing 10 m (4 per wavelength): the geometry carries it all, nothing is drawn. Spacing
    40/3 m (3 per wavelength, the middle of the fade): the geometry carries w = 1/2 (smoothstep
    at 1/2), the shader the other half, in phase, so the normals carry all of the slope: the
    variance added is (1/2 + 1/2)^2 - (1/2)^2 = 3/4 of the wave's."""
    gx, gy, added = F.draw(_pixels(50, 1.0 / 10.0, 0.5), _constants())
    assert np.all(gx == 0.0) and np.all(gy == 0.0) and np.all(added == 0.0)
    p = _pixels(50, 3.0 / 40.0, 0.5)
    assert lod.wave_fade(WAVELENGTH, lod.fade_band(40.0 / 3.0)) == pytest.approx(0.5)
    gx, gy, added = F.draw(p, _constants())
    whole = W.evaluate_points(ONE, p["X"], p["Y"], 7.25)
    np.testing.assert_allclose(gx, 0.5 * whole["gx"], atol=1e-9)
    np.testing.assert_allclose(gy, 0.5 * whole["gy"], atol=1e-9)
    np.testing.assert_allclose(added, 0.75 * VARIANCE, rtol=1e-9)


def test_a_wave_under_a_few_pixels_is_left_to_the_roughness():
    """8 pixels per wavelength or more: drawn whole; 4 or fewer: not at all; 6: smoothstep of
    (36 - 16) / (64 - 16) = 5/12, 3 (5/12)^2 - 2 (5/12)^3 = 0.37616."""
    for pixels, share in ((8.0, 1.0), (20.0, 1.0), (4.0, 0.0), (3.0, 0.0), (6.0, 0.376157407)):
        _, _, added = F.draw(_pixels(5, 1e-6, WAVELENGTH / pixels), _constants())
        np.testing.assert_allclose(added, VARIANCE * share**2, rtol=1e-6, atol=1e-15, err_msg=f"{pixels} px")


def test_a_grazing_view_foreshortens_the_waves_that_run_towards_the_camera():
    """The pixel 0.4 m wide (100 pixels per wavelength across the view) but stretched by q,
    |q| = 13.3 m along the direction from the camera: a wave running that way is 3 pixels long
    on screen, so it is not drawn; the same wave turned square to it is drawn whole."""
    q = WAVELENGTH / 3.0
    along = (q * math.cos(ANGLE), q * math.sin(ANGLE))
    across = (-q * math.sin(ANGLE), q * math.cos(ANGLE))
    _, _, added = F.draw(_pixels(5, 1e-6, 0.4, along), _constants())
    assert np.all(added == 0.0)
    _, _, added = F.draw(_pixels(5, 1e-6, 0.4, across), _constants())
    np.testing.assert_allclose(added, VARIANCE, rtol=1e-3)


def test_where_the_sea_stored_nothing_nothing_is_drawn():
    """Other objects with the sea's material (a preview mesh, a test sphere) have none of its
    attributes: an attribute reads 0 there."""
    zeros = {name: np.zeros(4) for name in F.PIXEL_INPUTS}
    for value in F.draw(zeros, _constants()):
        assert np.all(value == 0.0)


def test_the_shader_draws_the_33_steepest_waves_in_trios():
    rng = np.random.default_rng(5)
    amp, kx, ky = rng.uniform(0.01, 1.0, 40), rng.uniform(-1.0, 1.0, 40), rng.uniform(-1.0, 1.0, 40)
    pick = F.chosen(amp, kx, ky)
    variance = amp**2 * (kx**2 + ky**2)
    assert len(pick) == 33 and variance[pick].min() > np.delete(variance, pick).max()
    assert np.array_equal(F.chosen(amp[:16], kx[:16], ky[:16]), np.arange(16))
    # 16 waves: six trios, the last padded with two waves that draw nothing.
    waves = W.WaveSet(amp[:16], kx[:16], ky[:16], rng.uniform(0.5, 2.0, 16), rng.uniform(0.0, 6.0, 16))
    constants = _constants(waves)
    assert len(F.trios(constants)) == 6
    p = _pixels(30, 1e-3, 0.01)
    one_by_one = [F.draw(p, {n: v[i : i + 1] for n, v in constants.items()}) for i in range(16)]
    for got, want in zip(F.draw(p, constants), np.sum(one_by_one, axis=0), strict=True):
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-15)


def test_the_stretch_is_the_pixel_s_length_towards_the_camera():
    """A camera 10 m up, a point 200 m away along +y: the view meets the sea at sin(e) = 10/200.02,
    so a pixel f wide across the view is f / sin(e) long towards the camera: sqrt(f^2 + q^2)."""
    f = 0.05
    qx, qy, inverse = F.pixel(0.0, 200.0, f, 10.0)
    slant = math.hypot(200.0, 10.0)
    assert qx == 0.0 and math.hypot(f, qy) == pytest.approx(f * slant / 10.0, rel=1e-12)
    assert inverse == pytest.approx(1.0 / f**2)
