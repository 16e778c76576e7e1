"""The detail map's key (core.detail_layers.map_key): what decides that a sea needs a new map."""

import dataclasses

import numpy as np

from seawater_addon.core.detail_layers import map_key
from seawater_addon.core.params import SeaParams


def test_a_sea_read_back_at_blender_s_single_precision_keeps_its_map():
    # A scene file says gamma = 3.3; Blender's float property gives back 3.2999999523. Keyed in
    # double precision the first edit after a scene build made the map again, under a new name.
    made = SeaParams(gamma=3.3, wind_speed=7.3, fetch=12345.6)
    read_back = dataclasses.replace(
        made, **{f: float(np.float32(getattr(made, f))) for f in ("gamma", "wind_speed", "fetch")}
    )
    assert read_back.gamma != made.gamma
    assert map_key(read_back, 20.0, 512) == map_key(made, 20.0, 512)


def test_what_the_map_is_made_from_changes_its_key():
    base = SeaParams()
    key = map_key(base, 20.0, 512)
    for change in ({"gamma": 3.4}, {"wind_speed": base.wind_speed + 0.1}, {"seed": base.seed + 1}):
        assert map_key(dataclasses.replace(base, **change), 20.0, 512) != key
    assert map_key(base, 20.5, 512) != key and map_key(base, 20.0, 256) != key
