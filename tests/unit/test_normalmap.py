"""The paper's sphere-disc normal map (TexGenSphereNormalMap) and the sea-detail maps."""

import math

import numpy as np
import pytest

from seawater_addon.core import normalmap as NM
from seawater_addon.core import spectra
from seawater_addon.core.params import ParameterError, SeaParams


def world_normal(gen, u, v):
    """Decode the map at (u, v) back to object space through the sphere's tangent frame."""
    ts = NM.decode(np.array(gen.get_color(u, v)))
    N, T, B = NM.sphere_frame(u, v)
    return ts[0] * T + ts[1] * B + ts[2] * N


def test_image_equals_get_color_at_every_texel_centre():
    gen = NM.TexGenSphereNormalMap(4, 0.25)
    img = gen.image(24, 16)
    assert img.shape == (16, 24, 3) and img.dtype == np.float32
    for row in range(16):
        for col in range(24):
            u, v = (col + 0.5) / 24, (16 - row - 0.5) / 16
            assert np.allclose(img[row, col], gen.get_color(u, v), atol=1e-6)


def test_inside_a_disc_the_normal_is_the_sphere_normal_at_the_disc_centre():
    gen = NM.TexGenSphereNormalMap(10, 0.5)
    cu, cv = 0.35, 0.45  # a cell centre: (3 + 0.5) / 10, (4 + 0.5) / 10
    Nc = NM.sphere_frame(cu, cv)[0]
    for du, dv in [(0.0, 0.0), (0.03, 0.0), (-0.02, 0.03), (0.0, -0.045)]:
        assert np.allclose(world_normal(gen, cu + du, cv + dv), Nc, atol=1e-9)
    assert np.allclose(gen.get_color(cu, cv), (0.5, 0.5, 1.0))


def test_outside_the_discs_the_normal_is_the_smooth_sphere_normal():
    gen = NM.TexGenSphereNormalMap(4, 0.25)
    u, v = 0.01, 0.49  # a cell corner region: distance 0.9 cells from the centre
    assert gen.get_color(u, v) == (0.5, 0.5, 1.0)
    assert np.allclose(world_normal(gen, u, v), NM.sphere_frame(u, v)[0])


def test_the_largest_bump_radius_covers_every_cell_with_a_flat_facet():
    img = NM.TexGenSphereNormalMap(8, NM.BUMP_RADIUS_MAX).image(64)
    flat = np.all(np.abs(img - [0.5, 0.5, 1.0]) < 1e-6, axis=-1)
    # only the texels at the very disc centres stay (0, 0, 1); the rest are tilted facets
    assert flat.mean() < 0.05
    tangent_discs = NM.TexGenSphereNormalMap(8, 0.5).image(64)
    covered = ~np.all(np.abs(tangent_discs - [0.5, 0.5, 1.0]) < 1e-6, axis=-1)
    assert covered.mean() == pytest.approx(math.pi / 4, abs=0.05)  # pi r^2 of a unit cell


def test_every_allowed_map_points_above_the_surface():
    # the worst case the ranges allow: the fewest, widest discs; z is the encoded normal's third
    for n in (2, 3):
        z = NM.TexGenSphereNormalMap(n, NM.BUMP_RADIUS_MAX).image(256)[..., 2] * 2.0 - 1.0
        assert z.min() > 0.0, n
    # sqrt(1/2) reaches the corner: the cell's farthest texel, half a diagonal from the centre
    assert math.hypot(0.5, 0.5) <= NM.BUMP_RADIUS_MAX < math.hypot(0.5, 0.5) + 1e-3


def test_sphere_frame_is_orthonormal_and_right_handed():
    u, v = np.meshgrid(np.linspace(0.05, 0.95, 7), np.linspace(0.1, 0.9, 5))
    N, T, B = NM.sphere_frame(u, v)
    assert np.allclose(np.cross(T, B), N)
    assert np.allclose(np.sum(N * T, -1), 0) and np.allclose(np.linalg.norm(B, axis=-1), 1)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"resolution": 0}, "resolution"),
        ({"resolution": 1}, "resolution"),  # one disc spans the sphere: its rim points down
        ({"bump_radius": 0.0}, "bump_radius"),
        ({"bump_radius": -1.0}, "bump_radius"),
        ({"bump_radius": 0.75}, "bump_radius"),  # past the cell's corner (sqrt(1/2)) nothing changes
    ],
)
def test_bad_generator_settings_name_the_parameter(kwargs, name):
    with pytest.raises(ParameterError, match=f"^{name}"):
        NM.TexGenSphereNormalMap(**kwargs)


@pytest.mark.parametrize("size", [0, -3, NM.IMAGE_SIZE_MAX + 1])
def test_bad_image_sizes_are_refused(size):
    with pytest.raises(ParameterError, match="width size"):
        NM.TexGenSphereNormalMap().image(size, 8)


def detail(size=256, tile=20.0, k_min=2.0, spectrum="JONSWAP"):
    p = SeaParams(wind_speed=10.0, spectrum=spectrum, depth=1000.0)
    return NM.detail_normal_map(size, tile, lambda w: spectra.spectrum(p, w), k_min, 0.0, p.spreading, 1, p.depth), p


def test_detail_map_slopes_have_the_saturation_range_mean_square_slope():
    # Far above the peak (here k >= 2/m at 10 m/s, the peak is at 0.07/m) a deep-water
    # Pierson-Moskowitz sea is Phillips' saturation range F(k) = alpha/2 k^-3 (exp factor 0.9986),
    # so the slopes of the waves between k1 and k2 have the variance int k^2 F dk = alpha/2 ln(k2/k1).
    img, _ = detail(spectrum="PIERSON_MOSKOWITZ")
    n = NM.decode(img)
    sx, sy = -n[..., 0] / n[..., 2], -n[..., 1] / n[..., 2]
    k_hi = math.pi * 256 / 20.0  # the map's Nyquist: 40.2/m
    expected = 8.1e-3 / 2.0 * math.log(k_hi / 2.0)  # 0.0122
    assert np.mean(sx**2 + sy**2) == pytest.approx(expected, rel=0.1)


def test_detail_map_tiles_seamlessly():
    img, _ = detail()
    seam = np.abs(img[:, 0] - img[:, -1]).mean()
    interior = np.abs(img[:, 100] - img[:, 101]).mean()
    assert seam < 2.0 * interior
    seam_v = np.abs(img[0] - img[-1]).mean()
    assert seam_v < 2.0 * np.abs(img[100] - img[101]).mean()


def test_closed_form_equals_the_tangent_frame_projection():
    gen = NM.TexGenSphereNormalMap(7, 0.6)
    rng = np.random.default_rng(1)
    u, v = rng.random(500), rng.random(500) * 0.98 + 0.01
    frames = gen.normals(u, v)
    closed = np.array([gen.tangent_normal(a, b) for a, b in zip(u, v, strict=True)])
    assert np.allclose(frames, closed, atol=1e-12)


def test_bands_of_rows_assemble_the_whole_image():
    gen = NM.TexGenSphereNormalMap(6, 0.4)
    whole = gen.image(40, 30)
    bands = np.concatenate([gen.rows(40, 30, r, min(r + 7, 30)) for r in range(0, 30, 7)])
    assert np.array_equal(bands, whole)
