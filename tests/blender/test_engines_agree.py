"""EEVEE previews what Cycles checks: sample scenes in both engines, measured.

Metric: mean absolute difference of the 8-bit PNGs (display values 0..1), and the share of
5x5-pixel blocks whose mean differs by more than 0.05 in any channel (blocks average out
the engines' different sampling noise). Measured here at 160x90, EEVEE 4 / Cycles 32
samples on the default scene: mean 0.0056, blocks over 0.05: 0 % (session 24; the bounds of
core/agreement.py are 0.015 and 2 %).
"""

from pathlib import Path

import pytest

from seawater_addon.blender.batch import figures, render_setup, renderer, scene_build
from seawater_addon.blender.look import images
from seawater_addon.core import agreement
from seawater_addon.core.scene_file import load_scene

pytestmark = pytest.mark.render


# The sample scenes inside the bound today, measured on 5.2 at 160x90, EEVEE 4 / Cycles 32 samples,
# with EEVEE's share of a low mirror from the world (optics.eevee_sky_share, session 26): default
# 0.0055 / 0 %, deck 0.0109 / 1.0 %, helicopter 0.0039 / 0 %, storm 0.0046 / 0 %, underwater 0.0047 /
# 0 %, fig3 0.0010 / 0.2 %, fig4 0.0006 / 0 %, fig5 0.0107 / 0 %, fig6a 0.0066 / 0 %, fig6b 0.0066 /
# 0 %, fig7a 0.0115 / 0 %, fig7b 0.0093 / 0 %, fig8a 0.0037 / 0 %, fig8b 0.0059 / 0 %; at 16 / 64
# samples (SAMPLES) tropical_shallows 0.0107 / 0 % and boat 0.0081 / 1.2 %. Since session 24 the
# mirror directions are kept optics.REFLECTION_LIFT above the surface; before
# it (Cycles' own 0.01) default was 0.0068 / 0.9 %, boat 1.7 %, deck 1.2 %. With the bare mirror
# below the horizon the boat's hull was lit from below by the whole sky in EEVEE (3.0 %);
# tropical_shallows needs EEVEE's floor refracted by the detail map as Cycles' is (session 21,
# node_groups/floor.py).


# (EEVEE, Cycles) samples. A floor's caustics seen through the waves are a pattern finer than these
# pixels: EEVEE's 4 samples alias it (0.0181 from Cycles at 128 samples), 16 converge (0.0091); Cycles
# at 32 is itself 0.0114 from 128 (at 16 / 32, 5.2 gave 0.0133, 5.0 0.0130 and 4.5 0.0151).
# The boat's cockpit is darker in EEVEE (Cycles lights it with its sunlit inner walls, which face
# away from the camera: docs/light-model.md, "The boat's cockpit"); at 4 / 32 samples that put it
# outside before Blender 5.2 (5.0 0.0135 / 2.1 %, 4.5 0.0120 / 2.3 %; 5.2 0.0126 / 1.0 %), at 16 / 64
# inside on all three: 5.2 0.0084 / 1.2 %, 5.0 0.0085 / 1.6 %, 4.5 0.0076 / 1.6 % (session 25).
SAMPLES = {"tropical_shallows": (16, 64), "boat": (16, 64)}


@pytest.mark.parametrize(
    "name",
    [
        "default",
        "boat",
        "deck",
        "helicopter",
        "storm",
        "underwater",
        "fig3_sphere_normal_map",
        "fig4_sphere_normal_map",
        "fig5_realistic",
        "fig6a_no_reflection",
        "fig6b_reflection",
        "fig7a_no_refraction",
        "fig7b_refraction",
        "fig8a_no_normal_map",
        "fig8b_normal_map",
        "tropical_shallows",
    ],
)
def test_a_sample_scene_s_eevee_matches_cycles(root, tmp_path, name):
    import bpy

    before = bpy.context.scene
    spec = load_scene(root / "sample_scenes" / f"{name}.toml")
    scene = scene_build.build_scene(spec)
    px = {}
    try:
        for engine, samples in zip(("EEVEE", "CYCLES"), SAMPLES.get(name, (4, 32)), strict=True):
            render_setup.configure(scene, engine, samples=samples, resolution=(160, 90), deterministic=True)
            path = Path(tmp_path) / f"{engine}.png"
            renderer.render_still(scene, path)
            px[engine] = images.read_image(path)
    finally:
        bpy.data.scenes.remove(scene)
    assert bpy.context.scene == before
    eevee, cycles = px["EEVEE"], px["CYCLES"]
    assert eevee.std() > 0.05 and cycles.std() > 0.05  # real pictures: sky, sea, highlight
    measured = agreement.agreement(eevee, cycles)
    print(f"EEVEE vs Cycles: {measured}")
    assert measured.within, measured
    # make figures writes the same measure beside each pair in its contact sheet.
    row = {"name": name, "description": "", "images": {"eevee": "EEVEE.png", "cycles": "CYCLES.png"}}
    row["agreement"] = figures.pair_agreement(Path(tmp_path), row)
    assert row["agreement"] == measured
    figures.write_contact_sheet(Path(tmp_path), [row], ("EEVEE", "CYCLES"))
    assert str(measured) in (Path(tmp_path) / "index.md").read_text()
    assert str(measured) in (Path(tmp_path) / "index.html").read_text()


@pytest.mark.slow
@pytest.mark.parametrize("name", ["fig7a_no_refraction", "fig7b_refraction", "default"])
def test_the_middle_distance_agrees_at_twice_the_size(root, tmp_path, name):
    """The sea's far reflection at 320x180 (EEVEE 16 / Cycles 16), where EEVEE's screen trace
    decides it. Its rays that leave the sea's far waves low meet them again in the depth buffer
    where Cycles' see the sky; the precision at 0 (render_setup) and mirror directions kept
    optics.REFLECTION_LIFT above the surface take that out. fig7a: 0 % of blocks apart, against
    4.2 % with Cycles' own 0.01, 9.8 % with that and precision 1; fig7b 2.1 % at precision 1.
    default: the mirror directions near the level, where EEVEE's trace returns what the camera saw
    of the farther waves, take a share from the world (optics.eevee_sky_share): 0.0085 / 1.0 %,
    against 2.0 % without it."""
    import bpy

    scene = scene_build.build_scene(load_scene(root / "sample_scenes" / f"{name}.toml"))
    px = {}
    try:
        for engine in ("EEVEE", "CYCLES"):
            render_setup.configure(scene, engine, samples=16, resolution=(320, 180), deterministic=True)
            path = Path(tmp_path) / f"{engine}.png"
            renderer.render_still(scene, path)
            px[engine] = images.read_image(path)
    finally:
        bpy.data.scenes.remove(scene)
    measured = agreement.agreement(px["EEVEE"], px["CYCLES"])
    print(f"EEVEE vs Cycles at 320x180: {measured}")
    assert measured.within, measured
