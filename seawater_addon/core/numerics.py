# SPDX-License-Identifier: GPL-3.0-or-later
"""Numerical helpers that numpy 1.26 and 2.x spell differently (numpy 2 removed `np.trapz`,
numpy 1.26 lacks `np.trapezoid`): one spelling here, so the core runs on both."""

import numpy as np


def trapezoid(y, x=None, dx=1.0, axis=-1):
    """The trapezoid rule along `axis`, over sample points `x` or a uniform spacing `dx`."""
    y = np.asarray(y, np.float64)
    y = np.moveaxis(y, axis, -1)
    widths = dx if x is None else np.diff(np.asarray(x, np.float64))
    return np.sum(widths * (y[..., 1:] + y[..., :-1]) * 0.5, axis=-1)
