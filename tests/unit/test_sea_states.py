"""Sea states against measured oceanography: wave heights, peak periods, depth and swell.

The references are published laws, not this code's spectra: Pierson and Moskowitz (1964), the
JONSWAP fetch laws (Hasselmann et al. 1973), Kitaigorodskii's depth factor, the breaking limit.
"""

import math

import numpy as np
import pytest

from seawater_addon.core import sea_state
from seawater_addon.core import spectra as S
from seawater_addon.core import waves as W
from seawater_addon.core.params import SEA, ParameterError, SeaParams
from seawater_addon.core.presets import preset_sea

G = 9.80665


def u19_5(u10):
    # Neutral log profile with C_D = 1.3e-3, kappa = 0.4: 1 + 0.0901 ln(1.95) = 1.0602 (by hand).
    return 1.0602 * u10


def test_the_wind_is_u10_and_pierson_moskowitz_reads_it_at_19_5_m():
    assert S.wind_at(10.0, 19.5) == pytest.approx(u19_5(10.0), rel=1e-4)
    assert S.wind_at(10.0, 12.5) == pytest.approx(10.0 * (1 + 0.0901 * math.log(1.25)), rel=1e-3)
    assert "U10" in SEA["wind_speed"].doc and "19.5" in SEA["wind_speed"].doc


@pytest.mark.parametrize("u10", [5.0, 10.0, 15.0, 20.0, 25.0])
def test_pierson_moskowitz_sea_has_the_fully_developed_height(u10):
    # Pierson and Moskowitz (1964): Hs = 0.21 U19.5^2 / g. The default (automatic) band must hold it.
    p = SeaParams(spectrum="PIERSON_MOSKOWITZ", wind_speed=u10)
    assert W.make_waves(p).significant_height() == pytest.approx(0.21 * u19_5(u10) ** 2 / G, rel=0.10)


@pytest.mark.parametrize("spectrum", ["PIERSON_MOSKOWITZ", "JONSWAP", "PHILLIPS"])
@pytest.mark.parametrize("u10", [3.0, 8.0, 16.0, 25.0])
def test_the_automatic_band_holds_the_whole_spectrum(spectrum, u10):
    # Within 5% of the Hs of the whole spectrum; before the band was automatic, a 200 m band held
    # 0.41 of the variance of a 25 m/s sea.
    p = SeaParams(spectrum=spectrum, wind_speed=u10, depth=1e4)
    whole = S.significant_height(S.variance(lambda w: S.spectrum(p, w), 1e-3, 1e3, 200_000))
    assert W.make_waves(p).significant_height() == pytest.approx(whole, rel=0.05)
    assert W.band_warning(p) is None


def test_a_band_that_drops_the_peak_is_named():
    p = SeaParams(spectrum="PIERSON_MOSKOWITZ", wind_speed=20.0, max_wavelength=200.0)
    warning = W.band_warning(p)
    assert warning is not None and warning.startswith("max_wavelength:") and "longer than 200 m" in warning
    # Pierson-Moskowitz's variance below omega is exp(-beta (w0/omega)^4) of it (by hand): at 20 m/s
    # (w0 = g / U19.5 = 0.4625 rad/s) the 200 m wave (0.555 rad/s) leaves out exp(-0.74 x 0.482) = 70%.
    left_out = float(warning.split("left out, ")[1].split("%")[0]) / 100
    assert left_out == pytest.approx(0.70, abs=0.015)


@pytest.mark.parametrize("u10", [10.0, 20.0])
def test_peak_periods_follow_the_published_laws(u10):
    # Pierson-Moskowitz: omega_p = 0.877 g / U19.5; JONSWAP: g Tp / U10 = 0.286 (g F / U10^2)^(1/3)
    # while the sea is still growing (Shore Protection Manual 1984, from Hasselmann et al. 1973).
    pm = SeaParams(spectrum="PIERSON_MOSKOWITZ", wind_speed=u10, depth=1e4)
    assert 2 * math.pi / S.peak_frequency(pm) == pytest.approx(2 * math.pi * u19_5(u10) / (0.877 * G), rel=0.05)
    for fetch in (10e3, 30e3, 100e3):
        js = SeaParams(spectrum="JONSWAP", wind_speed=u10, fetch=fetch, depth=1e4)
        law = 0.286 * (G * fetch / u10**2) ** (1 / 3) * u10 / G
        assert 2 * math.pi / S.peak_frequency(js) == pytest.approx(law, rel=0.05)


def test_jonswap_heights_follow_the_fetch_law_with_its_known_excess():
    # g Hs / U10^2 = 1.6e-3 (g F / U10^2)^0.5. Hasselmann's laws for alpha and omega_p do not
    # integrate to exactly this law: the spectrum's Hs grows as F^0.56, so it exceeds the law by
    # 7% at 10 km and up to ~37% at 500 km (docs/sea-states.md). Bound: within 25% to 30 km, 40% beyond.
    for u10 in (17.0, 20.0):
        for fetch in (10e3, 30e3, 100e3, 300e3, 500e3):
            p = SeaParams(spectrum="JONSWAP", wind_speed=u10, fetch=fetch, depth=1e4)
            ratio = W.make_waves(p).significant_height() / S.fetch_limited_hs(u10, fetch)
            assert 0.95 < ratio < (1.25 if fetch <= 30e3 else 1.40), (u10, fetch, ratio)


def test_a_sea_stops_growing_once_fully_developed():
    # Past the developed fetch a longer fetch changes nothing, and the sea is about as high as
    # Pierson-Moskowitz's (JONSWAP's peak enhancement keeps it ~25% above).
    short, long_ = (SeaParams(spectrum="JONSWAP", wind_speed=5.0, fetch=f, depth=1e4) for f in (1e6, 1e7))
    assert W.make_waves(short).significant_height() == pytest.approx(W.make_waves(long_).significant_height())
    ratio = W.make_waves(long_).significant_height() / (0.21 * u19_5(5.0) ** 2 / G)
    assert 1.0 < ratio < 1.4


def test_kitaigorodskii_depth_factor_by_hand():
    # Phi = wh^2/2 below wh = 1, 1 - (2 - wh)^2 / 2 up to 2, then 1 (wh = omega sqrt(d / g)).
    d = 4.0
    w = np.array([0.5, 1.5, 3.0]) / math.sqrt(d / G)
    assert S.kitaigorodskii(w, d) == pytest.approx([0.125, 0.875, 1.0])


@pytest.mark.parametrize("depth", [0.5, 3.0])
def test_shallow_seas_are_depth_limited(depth):
    # Before: a 0.5 m deep sea had waves from -1.20 to +1.34 m. No crest-to-trough height may exceed
    # the breaking height 0.78 d (McCowan), measured on the evaluated surface over time.
    p = SeaParams(depth=depth, extent="PATCH", choppiness=0.8)
    ws = W.make_waves(p)
    xs = W.grid_coordinates(p.size, 129)
    lo, hi = np.inf, -np.inf
    for t in np.linspace(0.0, 60.0, 13):
        h = W.evaluate_grid(ws, xs, xs, t, p.choppiness)["height"]
        lo, hi = min(lo, h.min()), max(hi, h.max())
    assert hi - lo <= 0.78 * depth
    assert -lo < depth  # no trough reaches the floor
    deep = W.make_waves(SeaParams(depth=1e4)).significant_height()
    assert ws.significant_height() < 0.6 * deep  # the TMA factor took energy out, not only the cap


def test_a_swell_adds_its_own_height_period_and_direction():
    alone = SeaParams(wind_speed=0.0, swell_height=2.0, swell_period=12.0, swell_direction=90.0, swell_waves=16)
    ws = W.make_waves(alone)
    assert len(ws) == alone.waves + 16
    assert ws.significant_height() == pytest.approx(2.0, rel=0.01)
    swell = ws.amplitude > 0
    periods = 2 * np.pi / ws.omega[swell]
    energy = ws.amplitude[swell] ** 2
    assert np.sum(energy * periods) / np.sum(energy) == pytest.approx(12.0, rel=0.1)
    heading = np.degrees(np.arctan2(np.sum(energy * ws.ky[swell]), np.sum(energy * ws.kx[swell])))
    assert heading == pytest.approx(90.0, abs=8.0)
    # Added to a wind sea, variances add: Hs^2 = Hs_wind^2 + Hs_swell^2.
    wind = W.make_waves(SeaParams()).significant_height()
    both = W.make_waves(SeaParams(swell_height=2.0, swell_period=12.0)).significant_height()
    assert both == pytest.approx(math.hypot(wind, 2.0), rel=0.01)


def test_wave_table_size_is_bounded_with_the_swell():
    with pytest.raises(ParameterError, match="swell_waves"):
        SeaParams(waves=250, swell_height=1.0, swell_waves=8)


@pytest.mark.parametrize(
    "hs, code",
    [(0.0, 0), (0.05, 1), (0.3, 2), (1.0, 3), (2.0, 4), (3.0, 5), (5.0, 6), (7.0, 7), (12.0, 8), (15.0, 9)],
)
def test_wmo_sea_state_codes(hs, code):
    assert S.wmo_sea_state(hs)[0] == code


@pytest.mark.parametrize("resolution", [128, 256, 512])
@pytest.mark.parametrize("size", [200.0, 800.0, 1600.0])
def test_storm_foam_covers_the_measured_whitecap_fraction_on_any_grid(resolution, size):
    # Monahan and O'Muircheartaigh (1980), J. Phys. Oceanogr. 10: W = 3.84e-6 U10^3.41, 8.8% at the
    # storm's 19 m/s. Before the automatic threshold the storm preset gave 1.75% on the default grid.
    # The mean foam over the grid, at instants the threshold was not solved at, within 25% of W.
    sea = SeaParams(**{**preset_sea("storm", SeaParams(extent="PATCH").__dict__).__dict__, "size": size})
    sea = SeaParams(**{**sea.__dict__, "resolution": resolution})
    ws = W.make_waves(sea)
    threshold = sea_state.foam_threshold(sea, ws)
    xs = W.grid_coordinates(size, resolution)
    got = np.mean([W.foam_grid(ws, xs, xs, t, sea, threshold).mean() for t in (2.5, 31.0)])
    assert got == pytest.approx(3.84e-6 * 19.0**3.41, rel=0.25)


def test_without_choppiness_or_wind_there_is_no_foam():
    for sea in (SeaParams(choppiness=0.0), SeaParams(wind_speed=0.0, choppiness=1.0)):
        ws = W.make_waves(sea)
        xs = W.grid_coordinates(50.0, 33)
        assert W.foam_grid(ws, xs, xs, 1.0, sea, sea_state.foam_threshold(sea, ws)).max() == 0.0


def test_the_sea_states_page_is_current(root):
    from seawater_addon.core.sea_state_tables import markdown

    assert (root / "docs" / "sea-states.md").read_text() == markdown(), (
        "docs/sea-states.md is stale: regenerate it with make sea-states"
    )
