# SPDX-License-Identifier: GPL-3.0-or-later
"""The paper's light model (Section 3, Eqs. 2-6), each formula once.

Every function works on numpy arrays (the reference) and on node sockets (the shader);
the ``Formula`` ones also exist as node groups named "SeaWater ...".
Conventions: ``I`` is the incident direction (camera -> surface), ``V = -I`` points to the
viewer, ``L`` to the light, ``N`` is the unit normal on the air side. See docs/light-model.md
for the errata of the printed equations.
"""

from __future__ import annotations

from .expr import (
    PI,
    absolute,
    clamp,
    combine,
    dot,
    exp,
    greater,
    maximum,
    minimum,
    mix,
    normalize,
    scale,
    sqrt,
    vexp,
    vmix,
)
from .groups import formula

SHADER = "ShaderNodeTree"
# Smallest cosine in a denominator: keeps grazing pixels finite instead of NaN.
EPS_COS = 1e-4


def reflect(I, N):
    """Eq. 2: R = I - 2 N (N . I)."""
    return I - scale(N, 2.0 * dot(N, I))


# How far above the surface (R . Ng) a mirror direction is kept, where the view is not lower than
# that. Cycles keeps 0.01; EEVEE's screen trace takes a ray that low for a hit on the sea's own far
# waves, and draws the middle distance darker where Cycles sees the sky. From 0.05 (~3 degrees) its
# rays clear them: fig7a at 320x180 goes from 4.2 % of blocks apart to 0 %, and Cycles changes by
# 0.004 in the mean (docs/light-model.md, session 24).
REFLECTION_LIFT = 0.05


def valid_reflection_normal(Ng, V, N):
    """The shading normal N bent towards the geometric normal Ng (both facing the viewer V) just
    far enough that the mirror direction of V stays above the surface:
    R . Ng >= min(0.9 V.Ng, REFLECTION_LIFT).

    This is Cycles' ensure_valid_specular_reflection (Schuessler et al. 2017, "Microfacet-based
    normal mapping for robust Monte Carlo path tracing", as Cycles solves it in the plane of N and
    Ng), with a higher floor than Cycles' own 0.01. Cycles applies its rule inside its closures;
    EEVEE does not, so a strong normal map reflected the sea below the horizon in EEVEE and the sky
    in Cycles. Applied here, both engines shade with the same normal, and Cycles' own rule then
    finds nothing to bend.
    """
    R = scale(N, 2.0 * dot(N, V)) - V
    iz = dot(V, Ng)
    threshold = minimum(0.9 * iz, REFLECTION_LIFT)
    X = normalize(N - scale(Ng, dot(N, Ng)))
    ix = dot(V, X)
    a = maximum(ix * ix + iz * iz, 1e-12)
    b = 2.0 * (a + iz * threshold)
    c = (threshold + iz) * (threshold + iz)
    root = sqrt(maximum(b * b - 4.0 * a * c, 0.0))
    side = 2.0 * greater(ix * -1.0, 0.0) - 1.0  # + where V leans away from X, as Cycles picks it
    nz2 = clamp(0.25 * (b + side * root) / a, 0.0, 1.0)
    bent = scale(X, sqrt(1.0 - nz2)) + scale(Ng, sqrt(nz2))
    return normalize(vmix(bent, N, greater(dot(Ng, R), threshold)))


# EEVEE's screen trace answers a mirror direction near the level, or below it, with the radiance
# the camera saw where the ray meets the sea's farther waves; Cycles' ray meets them at a grazing
# angle, where they mirror the sky, and is brighter there. The camera saw those waves at about its
# own angle to the sea, so the steeper it looks down (V.z), the lower their Fresnel was and the
# darker EEVEE's answer against Cycles'. The world along R alone (EEVEE's probe) is brighter than
# Cycles' where the trace is right. EEVEE's material takes the share V.z, at most
# EEVEE_SKY_SHARE_MAX, of its mirror from the world along R for directions under the band's low
# end, fading to none at its high end. Measured against Cycles at 640x360 (blocks apart, none ->
# this): `default` 2.4 -> 1.4 %, `boat` 2.6 -> 2.1 %, `fig5` 1.7 -> 1.6 %, `deck` 1.1 -> 1.0 %,
# `fig6b` 0.7 -> 1.0 %. A share of 0.25 everywhere put `deck` at 1.8 % and `fig6b` at 1.4 %, V.z
# uncapped `fig5` at 2.1 %, and more of the world made it worse (docs/light-model.md, session 26).
EEVEE_SKY_BAND = (0.02, 0.08)
EEVEE_SKY_SHARE_MAX = 0.25


def eevee_sky_share(rz, vz):
    """The share of the mirror reflection EEVEE's material takes from the world along R rather
    than from its screen trace, for a mirror direction of height ``rz`` (R . z, world up) seen
    from a view direction of height ``vz`` (V . z, towards the viewer)."""
    lo, hi = EEVEE_SKY_BAND
    return clamp(vz, 0.0, EEVEE_SKY_SHARE_MAX) * clamp((hi - rz) * (1.0 / (hi - lo)), 0.0, 1.0)


def calm_sea(direction, ior):
    """What a calm sea of refractive index ``ior`` shows of the sky along ``direction`` (a mirrored
    world, and the sea material's copy of the world along R: look/sky_below.py): the sky looked up
    along the direction mirrored into the upper half, times a weight, 1 above the horizon and below
    it Schlick's F (Eq. 4) at the angle the sea meets the ray. Returns (lookup direction, weight)."""
    z = dot(direction, (0.0, 0.0, 1.0))
    mirrored = combine(dot(direction, (1.0, 0.0, 0.0)), dot(direction, (0.0, 1.0, 0.0)), absolute(z))
    f, _f0 = fresnel(absolute(z), 1.0, ior)
    return mirrored, maximum(greater(z, 0.0), f)


def schlick_f0(n1, n2):
    """Reflectance at normal incidence from the two refractive indices."""
    r = (n1 - n2) / (n1 + n2)
    return r * r


@formula(
    "SeaWater Fresnel",
    SHADER,
    inputs=[("Cosine", "FLOAT", 1.0), ("IOR Outside", "FLOAT", 1.0), ("IOR Inside", "FLOAT", 1.333)],
    outputs=[("Fresnel", "FLOAT"), ("F0", "FLOAT")],
)
def fresnel(cos_beta, n1, n2):
    """Eq. 4, Schlick: F = F0 + (1 - F0)(1 - cos beta)^5 with cos beta = V . H."""
    f0 = schlick_f0(n1, n2)
    one_minus = 1.0 - clamp(cos_beta, 0.0, 1.0)
    return f0 + (1.0 - f0) * (one_minus * one_minus * one_minus * one_minus * one_minus), f0


def fresnel_either_side(cos_i, n1, n2):
    """Schlick's Fresnel from either side of the surface: ``cos_i`` on the side of ``n1``. Going
    into the rarer medium (n1 > n2, the view from under water) Schlick takes the cosine on the
    rarer side, cos theta_t (Akenine-Moeller et al., Real-Time Rendering, 4th ed., 9.5), and F is
    1 past the critical angle asin(n2 / n1) (total internal reflection: Snell's window's edge).
    From the rarer side it is :func:`fresnel` at cos_i."""
    c = clamp(cos_i, 0.0, 1.0)
    sin_t2 = (n1 / n2) * (n1 / n2) * (1.0 - c * c)
    cos_t = sqrt(maximum(1.0 - sin_t2, 0.0))
    f, _f0 = fresnel(mix(c, cos_t, greater(n1, n2)), n1, n2)
    return maximum(f, greater(sin_t2, 1.0))


@formula(
    "SeaWater Beckmann",
    SHADER,
    inputs=[("Cos Alpha", "FLOAT", 1.0), ("Roughness", "FLOAT", 0.3)],
    outputs=[("D", "FLOAT")],
)
def beckmann(cos_alpha, m):
    """Eq. 6 as Beckmann wrote it: D = exp(-tan^2 a / m^2) / (pi m^2 cos^4 a).

    ``alpha`` is the angle between N and H (the paper's text says V and H: an erratum).
    """
    c = clamp(cos_alpha, EPS_COS, 1.0)
    c2 = c * c
    tan2 = (1.0 - c2) / c2
    m2 = m * m
    return exp(-tan2 / m2) / (PI * m2 * c2 * c2)


@formula(
    "SeaWater Geometry",
    SHADER,
    inputs=[("NdotH", "FLOAT", 1.0), ("NdotV", "FLOAT", 1.0), ("NdotL", "FLOAT", 1.0), ("VdotH", "FLOAT", 1.0)],
    outputs=[("G", "FLOAT")],
)
def geometric_attenuation(nh, nv, nl, vh):
    """Cook-Torrance masking and shadowing: min(1, 2 NH NV / VH, 2 NH NL / VH)."""
    vh = maximum(vh, EPS_COS)
    return minimum(1.0, minimum(2.0 * nh * nv / vh, 2.0 * nh * nl / vh))


@formula(
    "SeaWater Cook-Torrance",
    SHADER,
    inputs=[
        ("Normal", "VECTOR", (0.0, 0.0, 1.0)),
        ("View", "VECTOR", (0.0, 0.0, 1.0)),
        ("Light", "VECTOR", (0.0, 0.0, 1.0)),
        ("Roughness", "FLOAT", 0.3),
        ("IOR Outside", "FLOAT", 1.0),
        ("IOR Inside", "FLOAT", 1.333),
        ("Ks", "FLOAT", PI / 4.0),
        ("Irradiance", "FLOAT", 1.0),
    ],
    outputs=[("Specular", "FLOAT"), ("F", "FLOAT"), ("D", "FLOAT"), ("G", "FLOAT")],
)
def cook_torrance(N, V, L, m, n1, n2, ks, irradiance):
    """Eq. 5: ks F/pi D G / ((N.V)(N.L)) max(N.L, 0) E, with E = I/r^2 (point) or the sun's.

    With ks = pi/4 this is the normalised microfacet lobe F D G / (4 (N.V)(N.L)).
    """
    H = normalize(L + V)
    nh = dot(N, H)
    nv = dot(N, V)
    nl = dot(N, L)
    vh = dot(V, H)
    F, _f0 = fresnel(vh, n1, n2)
    D = beckmann(nh, m)
    G = geometric_attenuation(nh, nv, nl, vh)
    lit = greater(nl, 0.0) * greater(nv, 0.0)
    denom = maximum(nv, EPS_COS) * maximum(nl, EPS_COS)
    spec = ks * F / PI * D * G / denom * maximum(nl, 0.0) * irradiance * lit
    return spec, F, D, G


def refract(I, N, n1, n2):
    """Eq. 3, Snell: n1 sin(theta_I) = n2 sin(theta_T), from either side of the surface.

    Returns (T, tir): the transmitted direction and 1.0 where total internal reflection
    happens (then T is the reflected direction). ``N`` faces the side of index ``n1``.
    """
    below = greater(dot(I, N), 0.0)  # the ray travels along N: it comes from the n2 side
    Nf = scale(N, 1.0 - 2.0 * below)
    eta = mix(n1 / n2, n2 / n1, below)
    c1 = -dot(Nf, I)
    k = 1.0 - eta * eta * (1.0 - c1 * c1)
    tir = greater(0.0, k)
    T = scale(I, eta) + scale(Nf, eta * c1 - sqrt(maximum(k, 0.0)))
    return vmix(T, reflect(I, Nf), tir), tir


def sky_through_surface(ior):
    """The share of a uniform sky's irradiance that a flat surface lets down to a point under it,
    as a renderer that keeps radiance across the interface counts it (Cycles; no n^2 gain): the
    sky squeezed into Snell's window, 1 / n^2 of the hemisphere's cosine-weighted solid angle,
    times the hemispherical Fresnel transmittance, which with Schlick's F is
    1 - F0 - (1 - F0) / 21 (the mean of (1 - cos)^5 over cos-weighted directions is 1/21)."""
    f0 = schlick_f0(1.0, ior)
    return (1.0 - f0) * (20.0 / 21.0) / (ior * ior)


def sun_transmittance(L, depth, ior, absorption):
    """Beer-Lambert on the sun's way down to ``depth`` below a flat surface, per RGB channel:
    exp(-a depth / cos theta_t), theta_t the refracted sun ray's angle from the vertical
    (Snell: sin theta_t = sin theta_sun / ior). ``L`` points towards the sun."""
    cos_sun = dot(normalize(L), (0.0, 0.0, 1.0))
    sin_t2 = (1.0 - cos_sun * cos_sun) / (ior * ior)
    cos_t = sqrt(maximum(1.0 - sin_t2, 1e-6))
    return vexp(scale(absorption, -depth / cos_t))
