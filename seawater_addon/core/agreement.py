# SPDX-License-Identifier: GPL-3.0-or-later
"""How far an EEVEE preview is from its Cycles check (pure numpy).

The measure of issue #16: the mean absolute difference of display values (0..1), and the share
of 5x5-pixel blocks whose means differ by more than 0.05 in any channel. Blocks average out the
two engines' different sampling noise; the mean catches a difference spread over the frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BLOCK = 5  # pixels on a side
BLOCK_THRESHOLD = 0.05  # a block differs when a channel's mean differs by more than this
MEAN_BOUND = 0.015  # the bound on the mean absolute difference
BLOCK_SHARE_BOUND = 0.02  # the bound on the share of differing blocks


@dataclass(frozen=True)
class Agreement:
    mean_abs: float
    block_share: float

    @property
    def within(self) -> bool:
        return self.mean_abs <= MEAN_BOUND and self.block_share <= BLOCK_SHARE_BOUND

    def __str__(self):
        verdict = "within" if self.within else "outside"
        return (
            f"mean {self.mean_abs:.4f}, blocks {self.block_share:.1%} "
            f"({verdict} {MEAN_BOUND:g} / {BLOCK_SHARE_BOUND:.0%})"
        )


def blocks(x, n=BLOCK):
    """Means over n x n blocks of an (H, W, C) image (partial blocks at the edges dropped)."""
    h, w = x.shape[0] // n * n, x.shape[1] // n * n
    return x[:h, :w].reshape(h // n, n, w // n, n, -1).mean((1, 3))


def agreement(a, b) -> Agreement:
    """The measure between two display-referred images of one shape (colour channels only)."""
    a, b = np.asarray(a, np.float64)[..., :3], np.asarray(b, np.float64)[..., :3]
    if a.shape != b.shape:
        raise ValueError(f"images: expected one shape, got {a.shape} and {b.shape}")
    share = (np.abs(blocks(a) - blocks(b)).max(-1) > BLOCK_THRESHOLD).mean()
    return Agreement(float(np.abs(a - b).mean()), float(share))
