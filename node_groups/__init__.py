# SPDX-License-Identifier: GPL-3.0-or-later
"""The node-group library: each formula stated once, as numpy and as nodes.

Modules: ``expr`` (the two backends), ``groups`` (versioned get-or-create), ``optics``
(Eqs. 2-6 of the paper), ``waves`` (the height field of Eq. 1), ``sea`` (the Geometry
Nodes sea) and ``surface`` (the sea shader). Only ``sea`` and ``surface`` need ``bpy``,
and only when called.
"""
