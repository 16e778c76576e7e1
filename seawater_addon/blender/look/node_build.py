# SPDX-License-Identifier: GPL-3.0-or-later
"""Node creation for the glue that builds materials and worlds node by node."""

from typing import Any


def new_node(tree, idname: str) -> Any:
    """A new node of type ``idname`` in ``tree``.

    Typed as Any on purpose: the API stubs type ``nodes.new`` as returning the base ``Node``,
    which has none of the properties a particular node sets (``image``, ``sky_type``); the node
    properties are checked by the test matrix on every supported Blender instead.
    """
    return tree.nodes.new(idname)
