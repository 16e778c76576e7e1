"""The EEVEE-vs-Cycles measure, on images whose answer is worked out by hand."""

import numpy as np
import pytest

from seawater_addon.core import agreement as A


def test_one_block_off_by_a_tenth():
    a = np.zeros((10, 10, 3))
    b = a.copy()
    b[:5, :5] = 0.1  # one of four blocks, every channel
    m = A.agreement(a, b)
    assert m.mean_abs == pytest.approx(25 * 0.1 / 100)
    assert m.block_share == pytest.approx(0.25)
    assert not m.within


def test_a_single_bright_pixel_moves_the_mean_not_the_blocks():
    a = np.zeros((10, 10, 4))  # alpha is not compared
    b = a.copy()
    b[2, 2, :3] = 1.0  # its block's mean moves by 1/25 = 0.04, under 0.05
    b[..., 3] = 1.0
    m = A.agreement(a, b)
    assert m.mean_abs == pytest.approx(1 / 100)
    assert m.block_share == 0.0
    assert m.within
    assert str(m) == "mean 0.0100, blocks 0.0% (within 0.015 / 2%)"


def test_images_of_different_sizes_are_refused():
    with pytest.raises(ValueError, match="one shape"):
        A.agreement(np.zeros((4, 4, 3)), np.zeros((4, 5, 3)))
