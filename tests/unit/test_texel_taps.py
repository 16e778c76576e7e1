"""The detail map's hand-made bilinear lookup (node_groups.texel_taps), in numpy: four Closest
reads blended by their weights are bilinear interpolation between texel centres."""

import numpy as np
import pytest

from node_groups.texel_taps import bilinear, texel_taps


def closest(image, uv):
    """Blender's Closest lookup with Repeat: texel floor(u * size), wrapped (rows are v)."""
    size = image.shape[0]
    ix = np.floor(uv[..., 0] * size).astype(int) % size
    iy = np.floor(uv[..., 1] * size).astype(int) % size
    return image[iy, ix]


def lookup(image, uv):
    taps = texel_taps(uv, float(image.shape[0]))
    return bilinear(*(closest(image, t) for t in taps[:4]), taps[4])


def test_a_plane_through_the_texel_centres_is_read_back_exactly():
    # Bilinear interpolation reproduces any function linear in u and v (and the product uv)
    # from its values at the four surrounding centres: f = 0.2 + 0.3 u - 0.1 v + 0.5 u v.
    size = 16
    centres = (np.arange(size) + 0.5) / size
    u, v = np.meshgrid(centres, centres)
    f = 0.2 + 0.3 * u - 0.1 * v + 0.5 * u * v
    image = np.stack([f, 2.0 * f, np.zeros_like(f)], axis=-1)
    rng = np.random.default_rng(3)
    uv = np.zeros((500, 3))
    uv[:, :2] = rng.uniform(centres[0], centres[-1], (500, 2))  # inside the centres: no wrap
    want = 0.2 + 0.3 * uv[:, 0] - 0.1 * uv[:, 1] + 0.5 * uv[:, 0] * uv[:, 1]
    got = lookup(image, uv)
    np.testing.assert_allclose(got[:, 0], want, atol=1e-12)
    np.testing.assert_allclose(got[:, 1], 2.0 * want, atol=1e-12)


def test_hand_cases_of_a_two_texel_image():
    image = np.array([[[0.0] * 3, [1.0] * 3], [[2.0] * 3, [3.0] * 3]])  # rows v, columns u
    at = lambda u, v: lookup(image, np.array([[u, v, 0.0]]))[0, 0]  # noqa: E731
    assert at(0.25, 0.25) == pytest.approx(0.0)  # texel (0, 0)'s centre
    assert at(0.75, 0.75) == pytest.approx(3.0)
    assert at(0.5, 0.5) == pytest.approx(1.5)  # the mean of all four
    assert at(0.5, 0.25) == pytest.approx(0.5)  # halfway along the first row
    # Repeat: u = 0 is halfway between the last column's centre (-0.25) and the first's.
    assert at(0.0, 0.25) == pytest.approx(0.5)
    assert at(1.0, 0.25) == pytest.approx(0.5)
    assert at(7.75, -3.25) == pytest.approx(at(0.75, 0.75))  # whole tiles away
