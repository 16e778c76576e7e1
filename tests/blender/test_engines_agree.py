"""EEVEE previews what Cycles checks: sample scenes in both engines, measured.

Metric: mean absolute difference of the 8-bit PNGs (display values 0..1), and the share of
5x5-pixel blocks whose mean differs by more than 0.05 in any channel (blocks average out
the engines' different sampling noise). Measured here at 160x90, EEVEE 4 / Cycles 32
samples on the default scene: mean 0.0066-0.0074, blocks over 0.05: 0.0 %. The bounds
(core/agreement.py) are about twice that.
"""

from pathlib import Path

import pytest

from seawater_addon.blender.batch import figures, render_setup, renderer, scene_build
from seawater_addon.blender.look import images
from seawater_addon.core import agreement
from seawater_addon.core.scene_file import load_scene

pytestmark = pytest.mark.render


# The sample scenes inside the bound today (measured at 160x90, EEVEE 4 / Cycles 32 samples):
# default 0.0066-0.0074 / 0 %, helicopter 0.0042 / 0 %, underwater 0.0059 / 0.3 % (0.0320 / 27 %
# before EEVEE looked the sky up along the bent ray). Outside it (12-20): boat 0.0174 / 5.7 %,
# deck 0.0140 / 4.5 %, and the shallow and figure scenes (docs/light-model.md, #16).
@pytest.mark.parametrize("name", ["default", "helicopter", "underwater"])
def test_a_sample_scene_s_eevee_matches_cycles(root, tmp_path, name):
    import bpy

    before = bpy.context.scene
    spec = load_scene(root / "sample_scenes" / f"{name}.toml")
    scene = scene_build.build_scene(spec)
    px = {}
    try:
        for engine, samples in (("EEVEE", 4), ("CYCLES", 32)):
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
