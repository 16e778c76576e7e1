"""The trapezoid rule that stands in for numpy's (np.trapz in 1.x, np.trapezoid in 2.x)."""

import math

import numpy as np
import pytest

from seawater_addon.core.numerics import trapezoid


def test_exact_on_a_straight_line():
    # int_0^2 (3x + 1) dx = 6 + 2 = 8, exact for the trapezoid rule on any grid
    x = np.array([0.0, 0.3, 1.1, 2.0])
    assert trapezoid(3 * x + 1, x) == pytest.approx(8.0, abs=1e-12)


def test_uniform_spacing_and_its_error_term():
    # int_0^pi sin = 2; the rule's error is -(b - a) h^2 f''/12 on average: pi h^2 / 12 * (2/pi)
    n = 101
    h = math.pi / (n - 1)
    got = trapezoid(np.sin(np.linspace(0.0, math.pi, n)), dx=h)
    assert got == pytest.approx(2.0 - h * h / 6.0, rel=1e-6)


def test_along_an_axis():
    y = np.array([[0.0, 1.0, 2.0], [1.0, 1.0, 1.0]])
    assert trapezoid(y, dx=0.5, axis=1) == pytest.approx([1.0, 1.0])
    assert trapezoid(y, dx=1.0, axis=0) == pytest.approx([0.5, 1.0, 1.5])
