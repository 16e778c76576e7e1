# SPDX-License-Identifier: GPL-3.0-or-later
"""Files saved by older versions: rebuild their node groups in place when they load.

Every group carries its version (``seawater_version``); ``ensure()`` rebuilds an older one in
place, so modifiers and materials that use it keep working and no ``.001`` copy appears.
"""

from __future__ import annotations

import bpy

from ...node_library import node_groups

GROUPS = {
    node_groups.sea.NAME: (node_groups.sea.VERSION, node_groups.sea.ensure),
    node_groups.surface.NAME: (node_groups.surface.VERSION, node_groups.surface.ensure),
    node_groups.floating.NAME: (node_groups.floating.VERSION, node_groups.floating.ensure),
    node_groups.far_waves.NAME: (node_groups.far_waves.VERSION, node_groups.far_waves.ensure),
}


def outdated():
    """Names of this add-on's node groups in the file that are older than this version."""
    key = node_groups.groups.VERSION_KEY
    local = node_groups.groups.local_tree
    return [
        name for name, (version, _) in GROUPS.items() if local(name) is not None and local(name).get(key, 0) < version
    ]


def migrate():
    """Rebuild outdated groups in place; returns their names (the seas using them must then be
    re-derived: their inputs may have changed)."""
    names = outdated()
    for name in names:
        GROUPS[name][1]()
    return names


def merge_duplicates():
    """Fold "SeaWater Sea.001" & co. (appending a sea from another file brings its own copy)
    into the current group when both have the same version; returns the names removed."""
    key = node_groups.groups.VERSION_KEY
    removed = []
    formulas = [f for f in vars(node_groups.optics).values() if isinstance(f, node_groups.groups.Formula)]
    versions = {**{name: v for name, (v, _) in GROUPS.items()}, **{f.name: f.version for f in formulas}}
    for base, version in versions.items():
        main = node_groups.groups.local_tree(base)
        if main is None or main.get(key, 0) != version:
            continue
        for dup in [
            g for g in bpy.data.node_groups if g.name.startswith(base + ".") and g.name[len(base) + 1 :].isdigit()
        ]:
            if dup.get(key, 0) == version and dup.library is None:
                dup.user_remap(main)
                removed.append(dup.name)
                bpy.data.node_groups.remove(dup)
    return removed


def seas_before(version):
    """Seas of a file whose sea node group is older than ``version`` (read before migrate() stamps it)."""
    key = node_groups.groups.VERSION_KEY
    tree = node_groups.groups.local_tree(node_groups.sea.NAME)
    if tree is None or tree.get(key, 0) >= version:
        return []
    return [
        o
        for o in bpy.data.objects
        if o.type == "MESH"
        and o.seawater.is_sea  # pyright: ignore[reportAttributeAccessIssue]  registered by props
        and any(getattr(m, "node_group", None) == tree for m in o.modifiers)
    ]


def seas_before_extent():
    """Seas of a file saved before seas had an extent (sea group version < 4): they were patches,
    and stay patches (their settings read the new default, a horizon sea, otherwise)."""
    return seas_before(4)


def seas_before_cull():
    """Seas saved before a horizon sea could leave out the sea behind the camera (sea group
    version < 11): they keep the whole levels, so their renders stay as they were."""
    return seas_before(11)


def seas_before_side_cull():
    """Seas saved before a horizon sea could leave out the sea beside the camera's view (sea group
    version < 13): they keep it, so their renders stay as they were."""
    return seas_before(13)


def seas_before_foam_auto():
    """Seas saved before the foam threshold could be automatic (sea group version < 6): they keep
    the threshold they were saved with."""
    return seas_before(6)
