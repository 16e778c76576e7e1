"""The sample boat's shape (core.hull_shape): faces wind outwards (the dry hull's inside test
needs it) and the dry hull fits inside the open hull's walls."""

import numpy as np
import pytest

from seawater_addon.core import hull_shape

L, B, D, T, WALL = 5.0, 2.0, 1.0, 0.4, 0.05


def _normals(verts, faces):
    """Newell normals (any planar polygon) and centroids of the faces."""
    out, centres = [], []
    for f in faces:
        p = verts[list(f)]
        q = np.roll(p, -1, axis=0)
        out.append(0.5 * np.sum(np.cross(p, q), axis=0))
        centres.append(p.mean(0))
    return np.array(out), np.array(centres)


@pytest.mark.parametrize("shape", ["open", "dry"])
def test_every_face_points_away_from_the_hulls_axis(shape):
    verts, faces = hull_shape.open_hull(L, B, D, T) if shape == "open" else hull_shape.dry_hull(L, B, D, T, WALL)
    n, c = _normals(verts, faces)
    middle = np.array([0.0, 0.0, (D - T - T) / 2])  # a point inside, halfway up
    assert (np.einsum("ij,ij->i", n, c - middle) > 0).all()


def test_the_dry_hull_is_closed_with_the_volume_of_a_flared_prism():
    verts, faces = hull_shape.dry_hull(L, B, D, T, WALL)
    n, c = _normals(verts, faces)
    volume = np.sum(np.einsum("ij,ij->i", n, c)) / 3.0  # the divergence theorem: closed, outward
    # by hand: a frustum-like solid whose plan area goes from A_top to 0.36 A_top over its height
    # (plan pentagon: a (b) x (l/2 + l/3) rectangle and a triangle b x l/6)
    l, b, h = L - 2 * WALL, B - 2 * WALL, D - WALL
    top = b * (l / 2 + l / 6) + 0.5 * b * (l / 3)
    k = hull_shape.KEEL_NARROWING**2
    assert volume == pytest.approx(h / 3 * (top + top * k + np.sqrt(top * top * k)), rel=1e-9)


def test_the_dry_hull_lies_inside_the_open_hulls_outline():
    dry, _ = hull_shape.dry_hull(L, B, D, T, WALL)
    rim = hull_shape.outline(L, B)
    assert np.abs(dry[:, 0]).max() < np.abs(rim[:, 0]).max() and np.abs(dry[:, 1]).max() < L / 2
    assert dry[:, 2].min() > -T and dry[:, 2].max() == pytest.approx(D - T)
