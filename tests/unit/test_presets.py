"""Sea presets set a whole sea state, whatever came before, and leave the artist's layout."""

from dataclasses import asdict

import pytest

from seawater_addon.core import spectra
from seawater_addon.core import waves as W
from seawater_addon.core.params import ParameterError, SeaParams
from seawater_addon.core.presets import LAYOUT, PRESETS, preset_sea

ARTIST = asdict(SeaParams(extent="PATCH", size=640.0, resolution=300, seed=11, wind_direction=35.0, loop_period=30.0))


def apply(*names, start=ARTIST):
    current = dict(start)
    for name in names:
        current = asdict(preset_sea(name, current))
    return current


@pytest.mark.parametrize("first", [n for n, p in PRESETS.items() if p["sea"]])
@pytest.mark.parametrize("then", [n for n, p in PRESETS.items() if p["sea"]])
def test_a_sea_preset_does_not_depend_on_the_one_before(first, then):
    assert apply(first, then) == apply(then)


def test_tropical_shallows_then_storm_is_a_deep_storm():
    sea = apply("tropical_shallows", "storm")
    assert sea["depth"] == SeaParams().depth and sea["wind_speed"] == 19.0  # not 3 m deep


def test_storm_then_calm_leaves_no_storm_foam():
    calm = apply("storm", "calm")
    for key in ("foam_threshold", "foam_fade", "foam_history"):
        assert calm[key] == getattr(SeaParams(), key)


def test_presets_keep_the_artists_layout_and_water_presets_keep_the_waves():
    for name in PRESETS:
        sea = apply(name)
        assert {k: sea[k] for k in LAYOUT} == {k: ARTIST[k] for k in LAYOUT}
    assert apply("storm", "coastal") == apply("storm")


def test_a_preset_fixes_a_sea_in_an_error_state():
    broken = {**ARTIST, "min_wavelength": 8.0, "max_wavelength": 5.0}  # the panel allows this pair
    with pytest.raises(ParameterError, match="min_wavelength"):
        SeaParams(**broken)
    fixed = apply("moderate", start=broken)
    assert (fixed["min_wavelength"], fixed["max_wavelength"]) == (SeaParams().min_wavelength, 0.0)


@pytest.mark.parametrize("name", [n for n, p in PRESETS.items() if p["sea"]])
def test_each_sea_preset_says_what_it_is(name):
    # Its state table against the spectra (Hs, Tp), the WMO code of that Hs (code 3700) and the
    # Beaufort number its description names (WMO wind scale, U10). The mesh measures Hs too
    # (tests/blender/test_sea_states_mesh.py).
    sea = preset_sea(name, SeaParams().__dict__)
    state = PRESETS[name]["state"]
    assert W.make_waves(sea).significant_height() == pytest.approx(state["hs"], rel=0.03)
    assert spectra.peak_period(sea) == pytest.approx(state["tp"], rel=0.05)
    assert spectra.wmo_sea_state(state["hs"])[0] == state["wmo"]
    assert f"Beaufort {spectra.beaufort(sea.wind_speed)}" in PRESETS[name]["description"]
