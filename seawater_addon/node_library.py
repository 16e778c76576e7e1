# SPDX-License-Identifier: GPL-3.0-or-later
"""Where the node-group library lives: beside this package, in a checkout and installed.

The repository root is the extension root, so once installed the library is the sibling
package ``bl_ext.<repo>.seawater.node_groups``; in a checkout (tests, the command line) the
same directory is the top-level package ``node_groups``. Both are the same files.
"""

import importlib

_parent = __package__.rpartition(".")[0]
node_groups = importlib.import_module(f"{_parent}.node_groups" if _parent else "node_groups")
for _name in (
    "expr",
    "groups",
    "optics",
    "waves",
    "lod",
    "sea",
    "surface",
    "floating",
    "floor",
    "far_waves",
    "texel_taps",
):
    importlib.import_module(f"{node_groups.__name__}.{_name}")
