"""The height-field model (Eq. 1) and its ocean spectra, in numpy: metres and seconds."""

import numpy as np
import pytest

from seawater_addon.core import spectra as S
from seawater_addon.core import waves as W
from seawater_addon.core.params import GRID_RESOLUTION_MAX, ParameterError, SeaParams, check_grid_fits

G = 9.80665


def single_wave(wavelength, depth=1000.0, amplitude=1.0, direction=0.0):
    k = 2 * np.pi / wavelength
    w = np.sqrt(G * k * np.tanh(k * depth))
    return W.WaveSet(
        np.array([amplitude]),
        np.array([k * np.cos(direction)]),
        np.array([k * np.sin(direction)]),
        np.array([w]),
        np.array([0.0]),
    )


def crest_position(waves, t, wavelength):
    """Sub-sample position of the crest nearest x = 0 (parabolic fit through the maximum)."""
    x = np.linspace(-wavelength / 2, wavelength / 2, 4001)
    h = W.evaluate_points(waves, x, np.zeros_like(x), t)["height"]
    i = int(np.argmax(h))
    a, b, c = h[i - 1], h[i], h[i + 1]
    return x[i] + 0.5 * (a - c) / (a - 2 * b + c) * (x[1] - x[0])


@pytest.mark.parametrize(
    "wavelength, depth, expected_speed",
    [
        (100.0, 1000.0, 12.4923),  # deep water: c = sqrt(g L / 2 pi), hand-computed
        (100.0, 5.0, 6.8907),  # shallow: k d = 0.314, tanh = 0.3042, below sqrt(g d) = 7.00
        (10.0, 1000.0, 3.9507),
    ],
)
def test_crest_moves_at_the_phase_speed(wavelength, depth, expected_speed):
    waves = single_wave(wavelength, depth)
    dt = 0.5
    speed = (crest_position(waves, dt, wavelength) - crest_position(waves, 0.0, wavelength)) / dt
    assert speed == pytest.approx(expected_speed, rel=0.01)
    assert S.phase_speed(2 * np.pi / wavelength, depth) == pytest.approx(expected_speed, rel=1e-3)


def test_dispersion_inverts_in_deep_and_shallow_water():
    k = np.array([1e-3, 0.05, 0.5, 5.0])
    for depth in (2.0, 50.0, 4000.0):
        assert np.allclose(S.k_of_omega(S.omega_of_k(k, depth), depth), k, rtol=1e-9)
    assert S.omega_of_k(1.0, 1e5) == pytest.approx(np.sqrt(G))  # deep: omega^2 = g k
    assert S.omega_of_k(1e-3, 1.0) == pytest.approx(1e-3 * np.sqrt(G * 1.0), rel=1e-6)  # shallow: k sqrt(g d)


@pytest.mark.parametrize("waves", [8, 16, 64])
def test_wave_set_carries_the_band_variance_of_the_closed_form(waves):
    # Pierson-Moskowitz integrates in closed form: int_a^b S = alpha g^2 / (4 beta w0^4)
    # [exp(-beta (w0/w)^4)]_a^b, w0 = g / U19.5. In deep water (the TMA factor is 1 above
    # 2 sqrt(g/d) = 0.06 rad/s here) the components' variance sum A^2/2 must equal it.
    p = SeaParams(spectrum="PIERSON_MOSKOWITZ", wind_speed=9.0, waves=waves, depth=1e4, max_wavelength=300.0)
    a, b = (np.sqrt(G * 2 * np.pi / lam) for lam in (300.0, p.shortest_geometry_wavelength))
    w0 = G / (9.0 * S.wind_at(1.0, 19.5))
    alpha, beta = 8.1e-3, 0.74
    m0 = alpha * G**2 / (4 * beta * w0**4) * (np.exp(-beta * (w0 / b) ** 4) - np.exp(-beta * (w0 / a) ** 4))
    assert W.make_waves(p).significant_height() == pytest.approx(4 * np.sqrt(m0), rel=0.005)


def test_waves_shorter_than_the_grid_can_hold_are_left_out():
    coarse = SeaParams(extent="PATCH", size=1000.0, resolution=101, min_wavelength=1.0, max_wavelength=200.0, waves=32)
    assert coarse.nyquist_wavelength == pytest.approx(20.0)
    ws = W.make_waves(coarse)
    assert np.min(2 * np.pi / ws.k) >= 20.0 * 0.999  # no aliasing wave in the geometry
    with pytest.raises(ParameterError, match="resolution: 11 vertices over 1000 m hold no wave shorter than 200 m"):
        SeaParams(extent="PATCH", size=1000.0, resolution=11, max_wavelength=150.0)


def test_jonswap_peak_is_sharper_than_pierson_moskowitz():
    w = np.linspace(0.2, 3.0, 2000)
    pm = S.pierson_moskowitz(w, 10.0)
    js1 = S.jonswap(w, 10.0, 1e5, gamma=1.0)
    js = S.jonswap(w, 10.0, 1e5, gamma=3.3)
    wp = 22.0 * (G * G / (10.0 * 1e5)) ** (1 / 3)
    assert w[np.argmax(js)] == pytest.approx(wp, rel=0.01)
    assert js.max() / js1.max() == pytest.approx(3.3, rel=0.02)  # gamma multiplies the peak
    assert S.jonswap(w, 0.0, 1e5).max() == 0.0 and pm.max() > 0


def test_waves_are_deterministic_from_the_seed():
    p = SeaParams(waves=32, seed=5)
    a, b = W.make_waves(p), W.make_waves(p)
    c = W.make_waves(SeaParams(waves=32, seed=6))
    assert all(np.array_equal(getattr(a, f), getattr(b, f)) for f in ("amplitude", "kx", "ky", "omega", "phase"))
    assert not np.array_equal(a.phase, c.phase)


def test_directions_follow_the_wind():
    p = SeaParams(waves=256, wind_direction=60.0, spreading=16.0)
    ws = W.make_waves(p)
    theta = np.arctan2(ws.ky, ws.kx)
    mean = np.degrees(np.arctan2(np.mean(np.sin(theta)), np.mean(np.cos(theta))))
    assert mean == pytest.approx(60.0, abs=1.0)
    # cos^2s(theta/2) ~ exp(-s theta^2 / 4) for large s: a spread of sqrt(2/s) rad = 20 degrees
    spread = np.degrees(np.sqrt(np.mean((theta - np.radians(60.0)) ** 2)))
    assert 14.0 < spread < 26.0


@pytest.mark.parametrize("nx, x_shift", [(33, 0.0), (32, 0.0), (33, 7.0)])
def test_grid_fast_path_equals_direct_path(nx, x_shift):
    """Odd and even grids symmetric about x = 0 (the half-size products) and a shifted one."""
    ws = W.make_waves(SeaParams(waves=24, seed=3))
    xs = W.grid_coordinates(100.0, nx) + x_shift
    ys = W.grid_coordinates(100.0, 29) + 7.0
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    direct = W.evaluate_points(ws, X, Y, 4.2, chop=0.7)
    for t in (4.2, 4.2):  # the second call reads the cached x basis
        grid = W.evaluate_grid(ws, xs, ys, t, chop=0.7)
        for f in W.FIELDS:
            assert np.max(np.abs(grid[f].ravel() - direct[f])) < 1e-10, f
    planar = W.evaluate_grid_interleaved(ws, xs, ys, 4.2, 0.7, ("height", "jxy"), planar=True)
    assert np.max(np.abs(planar[:, 1].ravel() - direct["jxy"])) < 1e-10
    f32 = W.evaluate_grid(ws, xs, ys, 4.2, chop=0.7, dtype=np.float32)
    assert np.max(np.abs(f32["height"].ravel() - direct["height"])) < 1e-5  # metres, float32


def test_tiled_sea_matches_across_opposite_edges():
    p = SeaParams(tile=True, size=128.0, max_wavelength=128.0, min_wavelength=2.0, waves=64, choppiness=1.0)
    ws = W.make_waves(p)
    xs = W.grid_coordinates(p.size, 65)
    f = W.evaluate_grid(ws, xs, xs, 3.3, chop=1.0)
    for name in ("height", "dx", "dy"):
        assert np.max(np.abs(f[name][0, :] - f[name][-1, :])) < 1e-9
        assert np.max(np.abs(f[name][:, 0] - f[name][:, -1])) < 1e-9
    # and the field is not trivially constant
    assert np.std(f["height"]) > 0.05


def test_looping_sea_is_identical_one_period_later():
    p = SeaParams(loop_period=20.0, waves=48)
    ws = W.make_waves(p)
    xs = W.grid_coordinates(p.size, 17)
    a = W.evaluate_grid(ws, xs, xs, 1.7)["height"]
    b = W.evaluate_grid(ws, xs, xs, 21.7)["height"]
    c = W.evaluate_grid(ws, xs, xs, 11.7)["height"]
    assert np.max(np.abs(a - b)) < 1e-9
    assert np.max(np.abs(a - c)) > 0.1  # half a period later it is another sea
    assert W.sim_time(p, 21.7) == pytest.approx(1.7)


def test_choppy_height_at_finds_the_displaced_surface():
    ws = W.make_waves(SeaParams(waves=16, seed=2, choppiness=1.0))
    rest = np.array([[3.0, -4.0], [10.0, 25.0], [-30.0, 2.0]])
    f = W.evaluate_points(ws, rest[:, 0], rest[:, 1], 2.0, chop=1.0)
    world_x, world_y = rest[:, 0] + f["dx"], rest[:, 1] + f["dy"]
    assert np.max(np.abs(f["dx"])) > 0.05  # the points really moved sideways
    h = W.height_at(ws, world_x, world_y, 2.0, chop=1.0)
    assert np.max(np.abs(h - f["height"])) < 1e-6


def test_analytic_normal_and_jacobian_match_finite_differences():
    ws = W.make_waves(SeaParams(waves=8, seed=4, min_wavelength=8.0))
    chop, t, e = 0.8, 1.0, 1e-4
    x0, y0 = np.array([1.5]), np.array([-2.0])

    def pos(x, y):
        f = W.evaluate_points(ws, x, y, t, chop)
        return np.stack([x + f["dx"], y + f["dy"], f["height"]], -1)

    tx = (pos(x0 + e, y0) - pos(x0 - e, y0)) / (2 * e)
    ty = (pos(x0, y0 + e) - pos(x0, y0 - e)) / (2 * e)
    n = np.cross(tx, ty)
    n /= np.linalg.norm(n)
    f = W.evaluate_points(ws, x0, y0, t, chop)
    assert np.allclose(W.surface_normal(f), n, atol=1e-6)
    assert W.jacobian(f)[0] == pytest.approx(tx[0, 0] * ty[0, 1] - tx[0, 1] * ty[0, 0], abs=1e-6)


@pytest.mark.parametrize(
    "kwargs, name, allowed",
    [
        ({"resolution": 1}, "resolution", ">= 2"),
        ({"resolution": GRID_RESOLUTION_MAX + 1}, "resolution", f"<= {GRID_RESOLUTION_MAX}"),
        ({"size": 0.0}, "size", "> 0"),
        ({"size": -5.0}, "size", "> 0"),
        ({"wind_speed": -1.0}, "wind_speed", ">= 0"),
        ({"waves": 0}, "waves", ">= 1"),
        ({"depth": 0.0}, "depth", "> 0"),
        ({"size": float("nan")}, "size", "> 0"),
        ({"spectrum": "SINE"}, "spectrum", "one of"),
        ({"min_wavelength": 50.0, "max_wavelength": 10.0}, "min_wavelength", "below max_wavelength"),
    ],
)
def test_bad_sea_settings_name_the_parameter_and_range(kwargs, name, allowed):
    with pytest.raises(ParameterError) as e:
        SeaParams(**kwargs)
    assert str(e.value).startswith(name) and allowed in str(e.value)


def test_a_grid_that_does_not_fit_is_refused_before_allocation():
    with pytest.raises(ParameterError, match="resolution: a 2048x2048 grid needs"):
        check_grid_fits(2048, 2048, available_bytes=100 * 2**20)
    assert check_grid_fits(256, 256, available_bytes=2**40) > 0


def test_geometry_and_detail_map_meet_without_a_gap():
    # The detail normal map starts at the geometry's shortest wave, whichever limit sets it.
    fine = SeaParams(extent="PATCH", size=100.0, resolution=1001, min_wavelength=3.0, max_wavelength=80.0, waves=32)
    assert fine.nyquist_wavelength == pytest.approx(0.2)
    assert fine.shortest_geometry_wavelength == 3.0
    ws = W.make_waves(fine)
    assert np.min(2 * np.pi / ws.k) >= 3.0 * 0.999
    coarse = SeaParams(extent="PATCH", size=1000.0, resolution=101, min_wavelength=1.0, max_wavelength=200.0)
    assert coarse.shortest_geometry_wavelength == pytest.approx(20.0)


def _breaking_sea(**kw):
    p = SeaParams(
        extent="PATCH",
        size=60.0,
        resolution=48,
        waves=16,
        wind_speed=14.0,
        choppiness=2.5,
        foam_auto=False,
        foam_threshold=0.6,
        **kw,
    )
    return p, W.as_stored(W.make_waves(p)), W.grid_coordinates(p.size, p.resolution)


def _amount(waves, xs, t, p):
    return W.foam_grid(waves, xs, xs, t, SeaParams(**{**p.__dict__, "foam_fade": 0.0}), p.foam_threshold)


def test_foam_without_fade_is_where_the_surface_folds_now():
    p, waves, xs = _breaking_sea(foam_fade=0.0)
    f = W.evaluate_grid(waves, xs, xs, 3.0, p.choppiness)
    J = W.jacobian(f)
    foam = W.foam_grid(waves, xs, xs, 3.0, p, p.foam_threshold)
    assert 0.02 < (foam > 0).mean() < 0.6  # the test sea does break, in places
    assert np.array_equal(foam > 0, p.foam_threshold > J)
    assert np.allclose(foam[p.foam_threshold - p.foam_softness >= J], 1.0)


def test_remembered_foam_equals_a_frame_by_frame_bake():
    """History samples one frame apart (span 3 fade times over 18 samples at 24 fps, fade 0.25 s)
    reproduce the stateful accumulation a simulation bake would store, to its e^-3 tail."""
    fps, fade, history = 24.0, 0.25, 18
    p, waves, xs = _breaking_sea(foam_fade=fade, foam_history=history)
    frames = np.arange(40, 101)
    baked = W.foam_stateful([_amount(waves, xs, n / fps, p) for n in frames], 1 / fps, fade)
    for n, bake in zip(frames[-3:], baked[-3:], strict=True):
        live = W.foam_grid(waves, xs, xs, n / fps, p, p.foam_threshold)
        assert np.all(live <= bake + 1e-9)  # the window sees a subset of the bake's past
        assert np.max(bake - live) <= np.exp(-3.0) + 1e-9
        now = _amount(waves, xs, n / fps, p)
        assert np.all(live >= now) and (live > now + 0.05).mean() > 0.01  # foam outlives its crest


def test_foam_fades_with_the_e_folding_time():
    """A crest that broke 2 fade times ago leaves exp(-2) of its foam (samples land on it)."""
    fade, history = 1.0, 6  # samples every 0.5 s
    p, waves, xs = _breaking_sea(foam_fade=fade, foam_history=history)
    t = 5.0
    then = _amount(waves, xs, t - 2.0, p)
    live = W.foam_grid(waves, xs, xs, t, p, p.foam_threshold)
    assert np.all(live >= then * np.exp(-2.0) - 1e-9)
    assert np.all(live <= 1.0)
