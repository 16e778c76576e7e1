# SPDX-License-Identifier: GPL-3.0-or-later
"""The sample boat's shape: an open hull (a shell with a cockpit) and its dry hull (the closed
inner volume inside which the sea's surface is removed). Pure numpy: vertices and faces.

Seen from above the hull is a pentagon, square at the stern and pointed at the bow (+Y); the
keel's outline is the rim's narrowed, so the sides flare. The origin is at the waterline: the
keel lies ``draft`` below it, the rim ``depth - draft`` above. Faces wind counter-clockwise
seen from outside (their normals point out), as the dry hull's inside test needs.
"""

from __future__ import annotations

import numpy as np

KEEL_NARROWING = 0.6  # the keel's outline against the rim's (the sides flare out)


def outline(length, beam):
    """The rim's plan (x, y), counter-clockwise seen from above, starting at the port stern."""
    b, h = 0.5 * beam, 0.5 * length
    return np.array([(-b, -h), (b, -h), (b, h / 3.0), (0.0, h), (-b, h / 3.0)])


def _rings(length, beam, depth, draft, inset=0.0):
    rim = outline(length - 2.0 * inset, beam - 2.0 * inset)
    keel = rim * KEEL_NARROWING
    top = np.column_stack([rim, np.full(len(rim), depth - draft)])
    bottom = np.column_stack([keel, np.full(len(keel), -draft + inset)])
    return bottom, top


def _sides(n):
    """Quads from the bottom ring (0..n-1) to the top ring (n..2n-1), facing out."""
    return [(i, (i + 1) % n, n + (i + 1) % n, n + i) for i in range(n)]


def open_hull(length, beam, depth, draft):
    """(vertices (N, 3), faces): sides and bottom, open at the top."""
    bottom, top = _rings(length, beam, depth, draft)
    n = len(bottom)
    faces = [*_sides(n), tuple(reversed(range(n)))]  # the bottom faces down
    return np.vstack([bottom, top]), faces


def dry_hull(length, beam, depth, draft, wall):
    """(vertices, faces) of the closed volume inside the open hull's walls (``wall`` thick) up to
    its rim: the sea's surface in it is the water that would show in the cockpit."""
    bottom, top = _rings(length, beam, depth, draft, inset=wall)
    n = len(bottom)
    faces = [*_sides(n), tuple(reversed(range(n))), tuple(range(n, 2 * n))]
    return np.vstack([bottom, top]), faces
