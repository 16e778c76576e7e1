"""Scene files: every key checked, every error names the file, the key and the type."""

from pathlib import Path

import pytest

from seawater_addon.core.params import ParameterError
from seawater_addon.core.scene_file import load_scene, parse_scene

SAMPLES = sorted((Path(__file__).parents[2] / "sample_scenes").glob("*.toml"))


@pytest.mark.parametrize("path", SAMPLES, ids=[p.stem for p in SAMPLES])
def test_every_sample_scene_loads(path):
    spec = load_scene(path)
    assert spec.name and spec.render["resolution"][0] >= 16


def test_defaults_fill_missing_sections():
    spec = parse_scene({}, "empty.toml")
    assert spec.name == "empty" and spec.sea.size == 200.0 and spec.render["engine"] == "EEVEE"
    assert spec.shading["ior"] == pytest.approx(1.333)


@pytest.mark.parametrize(
    "doc, message",
    [
        ({"sea": {"wind_sped": 3.0}}, "f.toml: [sea] wind_sped: unknown sea setting"),
        ({"sea": {"wind_speed": "fast"}}, "f.toml: [sea] wind_speed: expected a number >= 0 and <= 60, got str 'fast'"),
        ({"sea": {"resolution": 1.5}}, "f.toml: [sea] resolution: expected an integer"),
        ({"camera": {"lens": -3}}, "f.toml: [camera] lens: expected a number >= 1"),
        ({"camera": {"location": [1, 2]}}, "f.toml: [camera] location: expected a list of 3 numbers"),
        ({"render": {"engine": "LUXCORE"}}, "f.toml: [render] engine: expected one of 'EEVEE', 'CYCLES'"),
        ({"render": {"resolution": [0, 10]}}, "f.toml: [render] resolution: width must be an integer"),
        ({"render": {"samples": True}}, "f.toml: [render] samples: expected an integer"),
        ({"sun": {"angle": float("inf")}}, "f.toml: [sun] angle: expected a number"),
        ({"shading": {"ior": 0.5}}, "f.toml: [shading] ior: expected a number >= 1"),
        ({"shading": {"water_color": [0.1, -0.2, 0.3]}}, "f.toml: [shading] water_color: expected non-negative"),
        ({"shading": {"roughness": -0.1}}, "f.toml: [shading] roughness: expected a number >= 0"),
        ({"sea": 3}, "f.toml: [sea]: expected a table, got int"),
        ({"lights": {}}, "f.toml: lights: unknown key"),
        ({"render": {"frame_start": 5, "frame_end": 2}}, "f.toml: [render] frame_end: expected >= frame_start"),
        ({"boat": {"enabled": True}, "sea": {"enabled": False}}, "f.toml: [boat] enabled: a boat needs the sea"),
        ({"boat": {"depth": 1.0, "draft": 1.2}}, "f.toml: [boat] draft: expected less than depth (1 m), got 1.2"),
        ({"boat": {"location": [1, 2, 3]}}, "f.toml: [boat] location: expected a list of 2 numbers"),
    ],
)
def test_bad_keys_and_values_are_named(doc, message):
    with pytest.raises(ParameterError) as e:
        parse_scene(doc, "f.toml")
    assert str(e.value).startswith(message), str(e.value)


def test_unreadable_and_malformed_files(tmp_path):
    with pytest.raises(ParameterError, match=r"cannot read the scene file"):
        load_scene(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[sea\nsize = 3\n")
    with pytest.raises(ParameterError, match=r"bad.toml: not valid TOML"):
        load_scene(bad)
    binary = tmp_path / "bin.toml"
    binary.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(ParameterError, match=r"not a UTF-8 text file"):
        load_scene(binary)


def test_the_scene_file_reference_is_current(root):
    from seawater_addon.core.scene_file import reference_markdown

    assert (root / "docs" / "scene-files.md").read_text() == reference_markdown(), (
        "docs/scene-files.md is stale: regenerate it with "
        "python -c 'from seawater_addon.core.scene_file import reference_markdown as r; print(r(), end=\"\")'"
    )


def test_presets_are_physically_sensible_and_nameable():
    from seawater_addon.core import waves as W
    from seawater_addon.core.presets import PRESETS

    hs = {}
    for name in PRESETS:
        spec = parse_scene({"preset": name}, "p.toml")
        hs[name] = W.make_waves(spec.sea).significant_height()
        assert spec.shading["water_color"] == PRESETS[name]["shading"]["water_color"]
    assert hs["calm"] < 0.1 < hs["moderate"] < hs["storm"]
    assert 3.0 < hs["storm"] < 12.0  # a gale's fully developed sea (0.21 U^2/g = 7.7 m at 19 m/s, band-limited)
    over = parse_scene({"preset": "storm", "sea": {"wind_speed": 15.0}}, "p.toml")
    assert over.sea.wind_speed == 15.0 and over.sea.choppiness == PRESETS["storm"]["sea"]["choppiness"]
    with pytest.raises(ParameterError, match=r"p.toml: preset: expected one of 'calm'"):
        parse_scene({"preset": "hurricane"}, "p.toml")


def test_water_absorption_is_pure_water_plus_organic_matter():
    from seawater_addon.core import presets as P

    # Pope & Fry (1997) at 650, 550, 450 nm, typed in from the paper
    assert P.water_absorption(0.0) == pytest.approx((0.340, 0.0565, 0.00922), abs=1e-4)
    # organic matter: 0.1 /m at 440 nm is exp(-0.014 * 10) of that at 450 nm
    blue = P.water_absorption(0.1)[2] - P.water_absorption(0.0)[2]
    assert blue == pytest.approx(0.1 * 0.86936, abs=1e-4)
    a = {k: P.PRESETS[k]["shading"]["absorption"] for k in ("clear_ocean", "tropical_shallows", "coastal")}
    assert a["clear_ocean"][2] < a["tropical_shallows"][2] < a["coastal"][2]  # blue dims as the water turns
    assert all(v[0] > v[1] for v in a.values())  # red always goes first


def test_a_band_that_drops_the_spectrum_s_energy_is_a_warning_naming_the_file(tmp_path):
    path = tmp_path / "gale.toml"
    path.write_text('[sea]\nspectrum = "PIERSON_MOSKOWITZ"\nwind_speed = 20.0\nmax_wavelength = 200.0\n')
    (warning,) = load_scene(path).warnings()
    assert warning.startswith(f"{path}: [sea] max_wavelength: waves longer than 200 m are left out")
    path.write_text('[sea]\nspectrum = "PIERSON_MOSKOWITZ"\nwind_speed = 20.0\n')  # automatic
    assert load_scene(path).warnings() == []


def test_files_as_farms_and_editors_write_them(tmp_path):
    path = tmp_path / "bom.toml"
    path.write_bytes(b"\xef\xbb\xbf" + b'[render]\nengine = "cycles"\nformat = "exr"\n')  # a BOM, lower case
    spec = load_scene(path)
    assert (spec.render["engine"], spec.render["format"]) == ("CYCLES", "EXR")
    with pytest.raises(ParameterError, match=r"name: expected a non-empty printable string"):
        parse_scene({"name": "sea\x00"}, "nul.toml")  # a NUL would crash the file writes later
    with pytest.raises(ParameterError, match=r"resolution: width must be an integer 4\.\.16384, got 3"):
        parse_scene({"render": {"resolution": [3, 2]}}, "tiny.toml")  # Blender would make it 4x4
    # a rule across two fields names the file and the table like a rule on one
    with pytest.raises(ParameterError, match=r"^x\.toml: \[sea\] min_wavelength: expected a number below"):
        parse_scene({"sea": {"min_wavelength": 50.0, "max_wavelength": 40.0}}, "x.toml")
