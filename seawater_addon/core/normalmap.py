# SPDX-License-Identifier: GPL-3.0-or-later
"""Normal maps: the paper's sphere-disc generator (Section 4) and sea-detail maps.

Tangent space follows Blender's Normal Map node (OpenGL style): x along +u, y along +v,
z along the surface normal, encoded as n * 0.5 + 0.5. Images are arrays of shape
(height, width, 3) in file order: row 0 is the top of the image, i.e. v = 1.
Pure numpy: no bpy.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .numerics import trapezoid
from .params import ParameterError, Spec, spec_table

IMAGE_SIZE_MAX = 16384

# One disc per row would span the whole sphere (its rim faces away: 31% of texels below the
# surface); from two on every disc normal stays above its texels' horizon. A radius of sqrt(1/2)
# reaches the cell's corners: beyond it nothing changes.
BUMP_RADIUS_MAX = 0.7072
NORMAL_MAP_SPECS = (
    Spec("resolution", int, 10, 2, 512, doc="Flat discs per row and column"),
    Spec(
        "bump_radius",
        float,
        0.5,
        0.0,
        BUMP_RADIUS_MAX,
        lo_open=True,
        doc="Disc radius in cell units (0.5: neighbours touch; 0.7072: the disc covers its cell)",
    ),
    Spec("size", int, 1024, 1, IMAGE_SIZE_MAX, doc="Side of the generated image in pixels"),
)
NORMAL_MAP = spec_table(NORMAL_MAP_SPECS)


def sphere_frame(u, v):
    """Position/normal N, tangent T (+u) and bitangent B (+v) of Blender's UV sphere.

    Blender's UV sphere puts v = 0 at the south pole (z = -1) and u = 0.5 on +X, so
    N = (sin(pi v) cos phi, sin(pi v) sin phi, -cos(pi v)) with phi = 2 pi (u - 0.5).
    (T, B, N) is right-handed, as the Normal Map node expects.
    """
    u = np.asarray(u, np.float64)
    v = np.asarray(v, np.float64)
    phi = 2.0 * np.pi * (u - 0.5)
    th = np.pi * v
    st, ct, sp, cp = np.sin(th), np.cos(th), np.sin(phi), np.cos(phi)
    N = np.stack([st * cp, st * sp, -ct], axis=-1)
    T = np.stack([-sp, cp, np.zeros_like(sp)], axis=-1)
    B = np.stack([ct * cp, ct * sp, st], axis=-1)
    return N, T, B


def encode(n):
    """Tangent-space unit normals -> colours in [0, 1]."""
    return np.asarray(n) * 0.5 + 0.5


def decode(c):
    n = np.asarray(c, np.float64) * 2.0 - 1.0
    return n / np.linalg.norm(n, axis=-1, keepdims=True)


def texel_centres(width, height):
    """(u, v) of every texel centre, arrays of shape (height, width), in file order."""
    u = (np.arange(width) + 0.5) / width
    v = (height - np.arange(height) - 0.5) / height
    return np.meshgrid(u, v, indexing="xy")


def check_image_size(width, height):
    NORMAL_MAP["size"].check(width, "width ")
    NORMAL_MAP["size"].check(height, "height ")


@dataclass(frozen=True)
class TexGenSphereNormalMap:
    """A sphere covered with small flat discs (the paper's Figures 3 and 4).

    ``resolution`` discs per row and column, centred on the (u, v) lattice with spacing
    1/resolution; ``bump_radius`` is the disc radius in cell units.
    """

    resolution: int = 10
    bump_radius: float = 0.5

    def __post_init__(self):
        NORMAL_MAP["resolution"].check(self.resolution)
        NORMAL_MAP["bump_radius"].check(self.bump_radius)

    def _cell(self, t):
        """Centre of the lattice cell holding t (scalar or array), clamped into [0, 1)."""
        n = self.resolution
        return (np.minimum(np.floor(t * n), n - 1) + 0.5) / n

    def disc(self, u, v):
        """Centre (cu, cv) of the disc the texel would belong to, and whether it is inside."""
        u = np.asarray(u, np.float64)
        v = np.asarray(v, np.float64)
        cu, cv = self._cell(u), self._cell(v)
        d = np.hypot((u - cu) * self.resolution, (v - cv) * self.resolution)
        return cu, cv, d <= self.bump_radius

    def tangent_normal(self, u, v):
        """Tangent-space normal at one (u, v): the paper's getColor before encoding.

        The disc centre's sphere normal Nc in the frame (T, B, N) at (u, v), with
        dphi = phi_c - phi and theta = pi v:
            Nc.T = sin(theta_c) sin(dphi)
            Nc.B = sin(theta_c) cos(theta) cos(dphi) - cos(theta_c) sin(theta)
            Nc.N = sin(theta_c) sin(theta) cos(dphi) + cos(theta_c) cos(theta)
        """
        n = self.resolution
        cu = (min(math.floor(u * n), n - 1) + 0.5) / n
        cv = (min(math.floor(v * n), n - 1) + 0.5) / n
        if math.hypot((u - cu) * n, (v - cv) * n) > self.bump_radius:
            return (0.0, 0.0, 1.0)
        dphi = 2.0 * math.pi * (cu - u)
        th, thc = math.pi * v, math.pi * cv
        sd, cd = math.sin(dphi), math.cos(dphi)
        st, ct, stc, ctc = math.sin(th), math.cos(th), math.sin(thc), math.cos(thc)
        return (stc * sd, stc * ct * cd - ctc * st, stc * st * cd + ctc * ct)

    def normals(self, u, v):
        """Tangent-space shading normals at arrays (u, v), from the frames (reference form)."""
        cu, cv, inside = self.disc(u, v)
        Nc, _, _ = sphere_frame(cu, cv)
        N, T, B = sphere_frame(u, v)
        ts = np.stack([np.sum(Nc * T, -1), np.sum(Nc * B, -1), np.sum(Nc * N, -1)], axis=-1)
        flat = np.zeros_like(ts)
        flat[..., 2] = 1.0
        return np.where(inside[..., None], ts, flat)

    def get_color(self, u, v):
        """The paper's getColor(u, v): one texel's colour, a tuple of three floats."""
        return tuple(c * 0.5 + 0.5 for c in self.tangent_normal(float(u), float(v)))

    def image(self, width, height=None):
        """The whole texture, equal to get_color at every texel centre (float32, file order)."""
        height = width if height is None else height
        check_image_size(width, height)
        return self.rows(width, height, 0, height)

    def rows(self, width, height, r0, r1):
        """Rows r0..r1 (file order) of the texture: lets a UI generate it in bands.

        The closed form of tangent_normal separates: dphi depends on the column only, theta
        and theta_c on the row only, so each channel is an outer product of two vectors.
        """
        n = self.resolution
        u = (np.arange(width) + 0.5) / width
        v = (height - np.arange(r0, r1) - 0.5) / height
        cu, cv = self._cell(u), self._cell(v)
        du2 = ((u - cu) * n) ** 2
        dv2 = ((v - cv) * n) ** 2
        dphi = 2.0 * np.pi * (cu - u)
        sd, cd = np.sin(dphi).astype(np.float32), np.cos(dphi).astype(np.float32)
        th, thc = np.pi * v, np.pi * cv
        st, ct, stc, ctc = (
            np.asarray(a, np.float32)[:, None] for a in (np.sin(th), np.cos(th), np.sin(thc), np.cos(thc))
        )
        out = np.empty((r1 - r0, width, 3), np.float32)
        np.multiply(stc, sd, out=out[..., 0])
        np.multiply(stc * ct, cd, out=out[..., 1])
        out[..., 1] -= ctc * st
        np.multiply(stc * st, cd, out=out[..., 2])
        out[..., 2] += ctc * ct
        outside = (dv2[:, None].astype(np.float32) + du2[None, :].astype(np.float32)) > np.float32(self.bump_radius**2)
        for c, flat in enumerate((0.0, 0.0, 1.0)):
            np.copyto(out[..., c], np.float32(flat), where=outside)
        out *= 0.5
        out += 0.5
        return out


def detail_normal_map(size_px, tile_m, spectrum_fn, k_min, wind_dir_rad, spreading, seed, depth):
    """A tileable tangent-space normal map of the waves shorter than the mesh can show.

    The lattice spectrum of a tile of ``tile_m`` metres is filled for |k| >= k_min with
    Gaussian amplitudes from ``spectrum_fn(omega)`` (a frequency spectrum), spread about
    the wind; the slopes come from one inverse FFT each (i kx h, i ky h). The map covers
    one tile in u (+x) and v (+y), so it repeats seamlessly.
    """
    from . import spectra

    check_image_size(size_px, size_px)
    if tile_m <= 0 or not np.isfinite(tile_m):
        raise ParameterError(f"tile: expected a number > 0 metres, got {tile_m!r}")
    rng = np.random.default_rng(seed)
    dk = 2.0 * np.pi / tile_m
    m = np.fft.fftfreq(size_px, d=1.0 / size_px)
    kx, ky = np.meshgrid(m * dk, m * dk, indexing="xy")  # [row=y, col=x]
    k = np.hypot(kx, ky)
    kk = np.where(k > 0, k, 1.0)
    omega = spectra.omega_of_k(kk, depth)
    # Variance per lattice cell: S(omega) domega/dk * D(theta) / k * dk^2 (polar -> cartesian).
    S = spectrum_fn(omega) * spectra.group_velocity(kk, depth)
    theta = np.arctan2(ky, kx) - wind_dir_rad
    D = np.cos(theta / 2.0) ** (2.0 * spreading)
    D /= trapezoid(np.cos(np.linspace(-np.pi, np.pi, 2049) / 2.0) ** (2.0 * spreading), dx=2 * np.pi / 2048)
    var = np.where(k >= k_min, S * D / kk * dk * dk, 0.0)
    # Unit complex Gaussians times sqrt(var): the real part then has variance var / 2 per
    # cell, the variance of one sinusoid of amplitude sqrt(var).
    h = (rng.standard_normal(k.shape) + 1j * rng.standard_normal(k.shape)) * np.sqrt(var)
    sx = np.real(np.fft.ifft2(1j * kx * h)) * size_px * size_px
    sy = np.real(np.fft.ifft2(1j * ky * h)) * size_px * size_px
    n = np.stack([-sx, -sy, np.ones_like(sx)], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    # FFT rows run along +y from y = 0; file rows run from v = 1 down.
    return encode(n[::-1]).astype(np.float32)
