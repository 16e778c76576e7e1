"""Sea states on the evaluated surface: the presets' heights and the storm's foam, as Blender makes them."""

import numpy as np
import pytest

from seawater_addon.blender.sea import sea_object
from seawater_addon.core import spectra
from seawater_addon.core.params import SeaParams
from seawater_addon.core.presets import PRESETS, preset_sea
from seawater_addon.node_library import node_groups


def heights_over_time(scene, obj, frames):
    out = []
    for f in frames:
        scene.frame_set(f)
        out.append(sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_HEIGHT))
    return np.concatenate(out)


@pytest.mark.parametrize("name", [n for n, p in PRESETS.items() if p["sea"]])
def test_each_preset_has_the_height_and_sea_state_its_table_says(scene, name):
    # Hs = 4 std(height) over a 64 m patch holding the band down to 1 m, sampled at 120 instants
    # 7.2 s of simulation apart (40 frames at 24 fps, time scale 4.3): a point's variance over time is
    # the sum of its waves' (A^2 / 2), independently of how far the patch reaches.
    layout = {"extent": "PATCH", "size": 64.0, "resolution": 129, "time_scale": 4.3}
    sea = preset_sea(name, {**SeaParams().__dict__, **layout})
    obj = sea_object.create_sea(scene.collection, sea)
    hs = 4.0 * float(np.std(heights_over_time(scene, obj, range(1, 4801, 40))))
    state = PRESETS[name]["state"]
    assert hs == pytest.approx(state["hs"], rel=0.1)
    assert spectra.wmo_sea_state(hs)[0] == state["wmo"]


def test_the_storm_s_foam_on_the_evaluated_mesh_covers_the_whitecap_fraction(scene):
    # Monahan and O'Muircheartaigh (1980): W = 3.84e-6 U10^3.41 = 8.8% at 19 m/s, within 25%,
    # with the threshold the modifier was given (automatic).
    sea = preset_sea("storm", {**SeaParams().__dict__, "extent": "PATCH", "size": 800.0, "resolution": 256})
    obj = sea_object.create_sea(scene.collection, sea)
    foam = np.concatenate(list(_foam(scene, obj, (12, 300))))
    assert float(foam.mean()) == pytest.approx(3.84e-6 * 19.0**3.41, rel=0.25)


def _foam(scene, obj, frames):
    for f in frames:
        scene.frame_set(f)
        yield sea_object.evaluated_attribute(obj, node_groups.sea.ATTR_FOAM)


@pytest.mark.parametrize("wind", [4.0, 14.0])
def test_a_patch_s_vertex_normals_carry_the_slopes_the_roughness_split_counts(scene, wind):
    """The automatic roughness leaves to Beckmann what the geometry's normals do not carry; on a
    patch those are Blender's vertex normals, which lose the waves near the grid's Nyquist
    (sea_state.geometry_slope_variance). Measured on the evaluated mesh, not assumed."""
    import bpy

    from seawater_addon.core import sea_state
    from seawater_addon.core import waves as W

    params = SeaParams(extent="PATCH", size=400.0, resolution=512, wind_speed=wind, seed=3)
    obj = sea_object.create_sea(scene.collection, params)
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    me = ev.to_mesh()
    try:
        n = np.empty(len(me.vertices) * 3)
        me.vertices.foreach_get("normal", n)
    finally:
        ev.to_mesh_clear()
    n = n.reshape(-1, 3)
    measured = float(np.mean((n[:, 0] ** 2 + n[:, 1] ** 2) / n[:, 2] ** 2))
    ws = W.make_waves(params)
    spacing = params.size / (params.resolution - 1)
    assert measured == pytest.approx(sea_state.geometry_slope_variance(ws, spacing, interpolated=False), rel=0.03)
    assert measured < 0.75 * sea_state.geometry_slope_variance(ws)  # sum (k A)^2 / 2 overcounts a patch
