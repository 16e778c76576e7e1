# SPDX-License-Identifier: GPL-3.0-or-later
"""The height field of Eq. 1 as a sum of directional waves, each term stated once.

One wave of amplitude A, wave vector k = (kx, ky), angular frequency w and phase p is

    theta = kx x + ky y - w t + p
    H     = A cos(theta)                            (the paper's height field)
    D     = -lambda (k/|k|) A sin(theta)            (Gerstner / choppy horizontal offset)
    dH/dx = -kx A sin(theta),  dH/dy = -ky A sin(theta)
    dDx/dx = -lambda kx^2/|k| A cos(theta) ... (the Jacobian of the horizontal map)

The Geometry Nodes sea sums :func:`wave_factors` over the wave table in a repeat zone; the
numpy reference (seawater_addon.core.waves) evaluates the same function directly at
arbitrary points, and a separable matrix form on grids, tested against both.
"""

from __future__ import annotations

from .expr import PI, clamp, cos, exp, floor, greater, maximum, muladd, safe_div, sin, sqrt

FOAM_SPAN = 3.0  # fade times the foam history covers: older foam weighs under e^-3 (5%)


# Which of cos(theta) and sin(theta) each term (H, Dx, Dy, dH/dx, dH/dy, Jxx, Jyy, Jxy) multiplies.
TRIG = ("cos", "sin", "sin", "sin", "sin", "cos", "cos", "cos")


def wave_coefficients(amp, kx, ky, chop):
    """The per-wave constants of the terms (H, Dx, Dy, dH/dx, dH/dy, Jxx, Jyy, Jxy).

    Jxx = dDx/dx, Jyy = dDy/dy, Jxy = dDx/dy = dDy/dx. They are single values in nodes,
    computed once per wave, not per vertex; the numpy grid path multiplies them into its bases.
    """
    k = sqrt(kx * kx + ky * ky)
    ux = safe_div(kx, k)
    uy = safe_div(ky, k)
    return (
        amp,
        -chop * ux * amp,
        -chop * uy * amp,
        -kx * amp,
        -ky * amp,
        -chop * ux * kx * amp,
        -chop * uy * ky * amp,
        -chop * ux * ky * amp,
    )


def wave_factors(x, y, t, amp, kx, ky, omega, phase, chop, fade=None):
    """Contribution of one wave as (coefficient, cos or sin of theta) per term, in the order
    of :data:`TRIG`; each term is their product, so a sum over waves costs one multiply-add per
    term and vertex (:func:`accumulate`). ``fade`` (a field, see lod.wave_fade) scales the wave
    where the geometry is too coarse to carry it."""
    theta = muladd(kx, x, muladd(ky, y, phase - omega * t))
    trig = {"cos": cos(theta), "sin": sin(theta)}
    if fade is not None:
        trig = {f: v * fade for f, v in trig.items()}
    return tuple((coef, trig[f]) for coef, f in zip(wave_coefficients(amp, kx, ky, chop), TRIG, strict=True))


def wave_terms(x, y, t, amp, kx, ky, omega, phase, chop, fade=None):
    """Contribution of one wave: (H, Dx, Dy, dH/dx, dH/dy, Jxx, Jyy, Jxy) (see wave_factors)."""
    return tuple(coef * trig for coef, trig in wave_factors(x, y, t, amp, kx, ky, omega, phase, chop, fade))


def wavelength(kx, ky):
    return 2.0 * PI / sqrt(kx * kx + ky * ky)


def accumulate(total, factor):
    """total + coefficient * trig: one step of a sum over waves."""
    coef, trig = factor
    return muladd(coef, trig, total)


def surface_normal(gx, gy, jxx, jyy, jxy):
    """The (unnormalised) normal of the displaced surface (x + Dx, y + Dy, H): the cross product of
    its tangents (1 + Jxx, Jxy, dH/dx) and (Jxy, 1 + Jyy, dH/dy); (-dH/dx, -dH/dy, 1) when J = 0."""
    return (jxy * gy - gx * (1.0 + jyy), gx * jxy - (1.0 + jxx) * gy, jacobian(jxx, jyy, jxy))


def jacobian(jxx, jyy, jxy):
    """Determinant of the horizontal map (x, y) -> (x + Dx, y + Dy); < 0 where it folds."""
    return (1.0 + jxx) * (1.0 + jyy) - jxy * jxy


def foam_amount(J, threshold, softness):
    """Foam coverage in [0, 1]: 0 where J >= threshold, 1 once J is softness below it."""
    return clamp((threshold - J) / softness, 0.0, 1.0)


def foam_history_samples(history, fade):
    """Past instants the foam remembers besides now: history - 1, none when fade is 0."""
    return (history - 1) * greater(fade, 0.0)


def foam_history_time(t, k, history, fade):
    """The k-th past instant: history samples spaced FOAM_SPAN * fade / history apart."""
    return t - k * (FOAM_SPAN / history) * fade


def foam_remembered(running, amount_k, k, history):
    """Accumulated foam: the largest past amount faded by exp(-age / fade).

    With samples one frame apart this equals the stateful bake
    foam_n = max(amount_n, foam_(n-1) * exp(-dt / fade)) up to the e^-FOAM_SPAN tail, but needs
    no state: any frame renders alone (farm chunks, scrubbing, a saved file).
    """
    return maximum(running, amount_k * exp(-FOAM_SPAN * k / history))


def wrap_time(t, period):
    """t modulo the loop period (t itself when period is 0): keeps float32 phases small."""
    return t - period * floor(safe_div(t, period))
