"""The light model (Eqs. 2-6) against values derived by hand and physical constants."""

import math

import numpy as np
import pytest

from seawater_addon.core.numerics import trapezoid
from seawater_addon.node_library import node_groups

O = node_groups.optics
WATER = 1.333


def unit(deg_from_normal, below=False):
    """Incident direction in the xz-plane making the given angle with the surface normal +z."""
    a = math.radians(deg_from_normal)
    return np.array([math.sin(a), 0.0, math.cos(a) if below else -math.cos(a)])


def angle(u, v):
    return math.degrees(math.acos(np.clip(np.dot(u, v) / np.linalg.norm(u) / np.linalg.norm(v), -1, 1)))


def test_fresnel_at_normal_incidence_is_f0_of_water():
    # ((1 - 1.333) / (1 + 1.333))^2 = 0.02036
    F, f0 = O.fresnel(1.0, 1.0, WATER)
    assert f0 == pytest.approx(0.0204, abs=5e-5)
    assert F == pytest.approx(f0)


def test_fresnel_goes_to_one_at_grazing_and_rises_monotonically():
    cos = np.linspace(1.0, 0.0, 101)
    F, _ = O.fresnel(cos, 1.0, WATER)
    assert F[-1] == pytest.approx(1.0)
    assert np.all(np.diff(F) >= 0)


@pytest.mark.parametrize("m", [0.1, 0.3, 0.6])
def test_beckmann_peak_and_normalisation(m):
    assert O.beckmann(1.0, m) == pytest.approx(1.0 / (math.pi * m * m))
    # int D(a) cos(a) d(omega) over the hemisphere = 2 pi int D cos sin da = 1
    a = np.linspace(0.0, math.pi / 2 - 1e-6, 200001)
    integral = 2 * math.pi * trapezoid(O.beckmann(np.cos(a), m) * np.cos(a) * np.sin(a), a)
    assert integral == pytest.approx(1.0, abs=2e-3)


def test_beckmann_uses_the_slope_exponent_not_a_wavelength():
    # D(45 deg) = exp(-tan^2 45 / m^2) / (pi m^2 cos^4 45) = exp(-1/m^2) * 4 / (pi m^2)
    m = 0.5
    assert O.beckmann(math.cos(math.pi / 4), m) == pytest.approx(math.exp(-4.0) * 4 / (math.pi * 0.25))


def test_reflection_of_a_45_degree_ray():
    I = unit(45.0)
    R = O.reflect(I, np.array([0.0, 0.0, 1.0]))
    assert np.allclose(R, [math.sqrt(0.5), 0.0, math.sqrt(0.5)])


def test_refraction_of_a_45_degree_ray_obeys_snell():
    N = np.array([0.0, 0.0, 1.0])
    T, tir = O.refract(unit(45.0), N, 1.0, WATER)
    assert tir == 0.0
    assert angle(T, -N) == pytest.approx(32.04, abs=0.01)  # asin(sin 45 / 1.333)
    assert np.linalg.norm(T) == pytest.approx(1.0)


def test_total_internal_reflection_beyond_48_6_degrees_from_below():
    N = np.array([0.0, 0.0, 1.0])
    critical = math.degrees(math.asin(1.0 / WATER))
    assert critical == pytest.approx(48.6, abs=0.05)
    T, tir = O.refract(unit(48.0, below=True), N, 1.0, WATER)
    assert tir == 0.0 and T[2] > 0  # leaves the water upwards
    assert angle(T, N) == pytest.approx(math.degrees(math.asin(WATER * math.sin(math.radians(48.0)))), abs=0.01)
    T, tir = O.refract(unit(49.0, below=True), N, 1.0, WATER)
    assert tir == 1.0 and T[2] < 0  # reflected back down
    assert np.allclose(T, O.reflect(unit(49.0, below=True), -N))


def test_geometric_attenuation_is_one_when_nothing_is_masked():
    assert O.geometric_attenuation(1.0, 1.0, 1.0, 1.0) == 1.0
    # grazing view: 2 NH NV / VH < 1 masks the facets
    assert O.geometric_attenuation(0.9, 0.1, 0.9, 0.5) == pytest.approx(2 * 0.9 * 0.1 / 0.5)


def test_cook_torrance_at_the_mirror_direction():
    # N = V = L: H = N, F = F0, D = 1/(pi m^2), G = 1, so Eq. 5 is ks F0 / pi / (pi m^2) * E.
    n = np.array([0.0, 0.0, 1.0])
    m, ks, E = 0.3, math.pi / 4, 2.5
    spec, F, _D, G = O.cook_torrance(n, n, n, m, 1.0, WATER, ks, E)
    f0 = ((1 - WATER) / (1 + WATER)) ** 2
    assert spec == pytest.approx(ks * f0 / math.pi / (math.pi * m * m) * E)
    assert (F, G) == (pytest.approx(f0), 1.0)


def test_cook_torrance_off_the_mirror_direction():
    # Hand-derived, N up, V 20 degrees to one side, L 80 degrees to the other: H lies 30 degrees
    # from N, so N.H = cos 30, V.H = L.H = cos 50, N.V = cos 20, N.L = cos 80. F is Schlick's at
    # V.H (not N.H), D Beckmann's at N.H, and G the light's masking 2 (N.H)(N.L)/(V.H) = 0.468.
    c = lambda deg: math.cos(math.radians(deg))  # noqa: E731
    n = np.array([0.0, 0.0, 1.0])
    v = np.array([-math.sin(math.radians(20)), 0.0, c(20)])
    light = np.array([math.sin(math.radians(80)), 0.0, c(80)])
    m, ks, E = 0.3, 1.0, 2.0
    spec, F, D, G = O.cook_torrance(n, v, light, m, 1.0, WATER, ks, E)
    f0 = ((1 - WATER) / (1 + WATER)) ** 2
    want_f = f0 + (1 - f0) * (1 - c(50)) ** 5
    want_d = math.exp(-(math.tan(math.radians(30)) ** 2) / m**2) / (math.pi * m**2 * c(30) ** 4)
    want_g = 2 * c(30) * c(80) / c(50)
    assert (F, D, G) == (pytest.approx(want_f), pytest.approx(want_d), pytest.approx(want_g))
    assert want_g < 1.0  # the masking branch, not the unmasked 1
    assert spec == pytest.approx(ks * want_f / math.pi * want_d * want_g / (c(20) * c(80)) * c(80) * E)


def test_cook_torrance_is_dark_when_the_light_is_below_the_surface():
    n = np.array([0.0, 0.0, 1.0])
    spec, *_ = O.cook_torrance(n, unit(30.0) * -1, np.array([0.0, 0.6, -0.8]), 0.3, 1.0, WATER, 1.0, 1.0)
    assert spec == 0.0


def test_formulas_evaluate_on_arrays():
    rng = np.random.default_rng(0)
    N = O.normalize(rng.normal(size=(100, 3)) * [0.2, 0.2, 1] + [0, 0, 3])
    V = O.normalize(rng.normal(size=(100, 3)) + np.array([0, 0, 2]))
    L = np.broadcast_to(O.normalize(np.array([0.3, 0.2, 1.0])), (100, 3))
    spec, _F, _D, _G = O.cook_torrance(N, V, L, 0.2, 1.0, WATER, 1.0, 1.0)
    assert spec.shape == (100,) and np.all(np.isfinite(spec)) and np.all(spec >= 0)


@pytest.mark.parametrize(
    ("view", "floor"),
    [(80.0, 0.05), (88.0, 0.9 * math.cos(math.radians(88.0)))],  # the fixed floor, then 0.9 V.Ng
)
def test_a_normal_that_would_reflect_below_the_surface_is_bent_just_enough(view, floor):
    # Cycles' rule with a higher floor: the mirror direction of the view stays at least
    # min(0.9 V.Ng, 0.05) above the surface. A view 80 degrees from the zenith (V.Ng = 0.174) and a
    # normal tilted 10 degrees away from it would reflect into the water (R.Ng = -0.17); bent in the
    # plane of N and Ng, R.Ng is exactly 0.05. At 88 degrees (V.Ng = 0.0349) the floor is 0.0314:
    # no mirror direction may be lower than 0.9 of the view's own.
    optics = node_groups.optics
    ng = np.array([0.0, 0.0, 1.0])
    v = np.array([np.sin(np.radians(view)), 0.0, np.cos(np.radians(view))])
    for tilt, bent in ((-10.0, True), (0.5, False)):
        n = np.array([np.sin(np.radians(tilt)), 0.0, np.cos(np.radians(tilt))])
        got = optics.valid_reflection_normal(ng, v, n)
        r = 2 * np.dot(got, v) * got - v
        if bent:
            assert np.dot(r, ng) == pytest.approx(floor, abs=1e-6) and abs(got[1]) < 1e-12
            assert np.linalg.norm(got) == pytest.approx(1.0)
        else:
            assert got == pytest.approx(n)  # a normal that already works is left alone


@pytest.mark.parametrize("elevation", [90.0, 70.0, 30.0, 5.0])
def test_the_suns_way_down_follows_snell_and_beer_lambert(elevation):
    """Hand-derived: the sun at elevation e refracts to theta_t with sin theta_t = cos e / n, and
    each channel keeps exp(-a d / cos theta_t) of its light over d metres down."""
    n, d, a = 1.333, 3.0, np.array([0.34, 0.0565, 0.0092])
    e = np.radians(elevation)
    L = np.array([np.cos(e), 0.0, np.sin(e)]) * 2.0  # any length: only its direction counts
    theta_t = np.arcsin(np.cos(e) / n)
    want = np.exp(-a * d / np.cos(theta_t))
    assert O.sun_transmittance(L, d, n, a) == pytest.approx(want, rel=1e-9)
    if elevation == 90.0:  # straight down: the path is the depth
        assert O.sun_transmittance(L, d, n, a) == pytest.approx(np.exp(-a * d))


def test_the_sky_under_a_flat_surface_is_snells_window_times_fresnel():
    # A different method: trace the directions under the water. Each direction within the window
    # (theta_w < asin(1/n)) sees the sky along its refracted air direction with radiance (1 - F),
    # F Schlick's at the air-side cosine, and adds cos(theta_w) d(omega_w); a uniform sky of
    # radiance 1 gives pi over the whole hemisphere in air.
    n = 1.333
    theta_w = np.linspace(0.0, math.asin(1.0 / n), 200001)
    sin_a = np.clip(n * np.sin(theta_w), 0.0, 1.0)
    cos_a = np.sqrt(1.0 - sin_a**2)
    f, _f0 = node_groups.optics.fresnel(cos_a, 1.0, n)
    irradiance = trapezoid((1.0 - f) * np.cos(theta_w) * 2.0 * math.pi * np.sin(theta_w), theta_w)
    assert node_groups.optics.sky_through_surface(n) == pytest.approx(irradiance / math.pi, rel=1e-4)
    assert node_groups.optics.sky_through_surface(n) == pytest.approx(0.525, abs=1e-3)


@pytest.mark.parametrize(
    ("rz", "vz", "share"),
    [(-0.3, 0.1, 0.1), (0.0, 0.6, 0.25), (0.02, 0.1, 0.1), (0.05, 0.1, 0.05), (0.05, 0.3, 0.125), (0.08, 0.3, 0.0)],
)
def test_eevee_takes_the_view_s_height_of_a_low_mirror_from_the_world_up_to_a_quarter(rz, vz, share):
    # Hand-derived from the band (0.02, 0.08) and the cap 0.25: a view 0.1 up takes 0.1 of a
    # mirror under 0.02, one 0.6 up a quarter; at R.z = 0.05, halfway up the band, half of that
    # (0.1 -> 0.05, 0.3 capped to 0.25 -> 0.125); none from 0.08 on.
    assert O.eevee_sky_share(np.array(rz), np.array(vz)) == pytest.approx(share, abs=1e-12)


@pytest.mark.parametrize("degrees_down", [10.0, 60.0])
def test_the_calm_sea_shows_the_mirrored_sky_times_schlick_s_f_below_the_horizon(degrees_down):
    # By hand, F0 = (0.333 / 2.333)^2 = 0.020373: 10 degrees down, (1 - sin 10)^5 = 0.82635^5 =
    # 0.38531, F = 0.020373 + 0.979627 x 0.38531 = 0.39783; 60 degrees down, (1 - 0.86603)^5 =
    # 4.314e-5, F = 0.020415. Above the horizon: the sky itself, weight 1, looked up unmirrored.
    want = {10.0: 0.39783, 60.0: 0.020415}[degrees_down]
    e = math.radians(degrees_down)
    down = np.array([math.cos(e) * 0.6, math.cos(e) * 0.8, -math.sin(e)])
    look, weight = O.calm_sea(down, WATER)
    assert look == pytest.approx(down * [1.0, 1.0, -1.0]) and weight == pytest.approx(want, abs=5e-5)
    look, weight = O.calm_sea(down * [1.0, 1.0, -1.0], WATER)
    assert look == pytest.approx(down * [1.0, 1.0, -1.0]) and weight == 1.0
