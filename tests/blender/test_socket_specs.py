"""The node groups' sockets state the parameter tables' defaults and ranges (a socket row and its
Spec are the same setting written twice: this holds them together)."""

import math

import pytest

from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.blender.ui.props import _OPEN_MIN
from seawater_addon.core.params import SEA, SHADING
from seawater_addon.node_library import node_groups

CASES = [
    (node_groups.sea.INPUTS, SEA, dict(sea_object._INPUTS)),
    (node_groups.surface.INPUTS, SHADING, {s: k for k, s in shading._SOCKETS.items()}),
]


def rows(inputs):
    return {row[0]: row for row in inputs}


@pytest.mark.parametrize(("inputs", "table", "mapping"), CASES, ids=["sea", "surface"])
def test_every_mapped_socket_has_its_specs_default_and_range(inputs, table, mapping):
    by_name = rows(inputs)
    for socket, key in mapping.items():
        spec, row = table[key], by_name[socket]
        default = row[2]
        if spec.kind is tuple:
            assert tuple(default[: spec.length]) == pytest.approx(spec.default), socket
        elif spec.kind is bool:
            assert float(default) == float(spec.default), socket
        else:
            assert default == pytest.approx(spec.default), socket
        if len(row) > 3 and spec.kind is bool:  # a switch: 0 (off) to 1 (on)
            assert (row[3], row[4]) == (0.0, 1.0), socket
        elif len(row) > 3:  # a socket range: the spec's, "> lo" as Blender's properties write it
            lo = spec.lo + (_OPEN_MIN if spec.lo_open else 0.0) if spec.lo is not None else -math.inf
            assert (row[3], row[4]) == pytest.approx((lo, spec.hi)), socket
