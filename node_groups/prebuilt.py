# SPDX-License-Identifier: GPL-3.0-or-later
"""The node groups as built, kept in a .blend file and appended in place of building them again.

Building the groups from code costs a fresh process ~14 s: Blender updates the whole tree after
every node and link added, so a tree's cost grows with the square of its size, and the sea's has
~1400 nodes (2000 Math nodes in one tree: 4.8 s; in eight trees of 250: 0.64 s). Every
command-line render, farm task and first Add Sea of a session paid it. Appending the groups from
the file the first build wrote takes a fraction of a second.

The file is named for the Blender build and a digest of this package's source, so an edited
formula or a new group version is never read from an old file. It is read only into a file with
none of the library's groups yet (appending one group beside copies of its subgroups would make
``.001`` copies); any group it lacks is built from code as before, and the file is written again.
``SEAWATER_NODE_CACHE`` names its folder; set to an empty string it turns the file off.
"""

from __future__ import annotations

import functools
import hashlib
import os
import sys
import tempfile
from pathlib import Path

PREFIX = "SeaWater "  # every group the library builds is named so
ENV = "SEAWATER_NODE_CACHE"
SOURCE_KEY = "seawater_source"  # on a group built from code: the digest of the source that built it


@functools.cache
def digest() -> str:
    """Of this package's source: what the groups are built from."""
    h = hashlib.sha256()
    for p in sorted(Path(__file__).parent.glob("*.py")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    return h.hexdigest()[:16]


def folder() -> Path | None:
    """Where the file lives: ``SEAWATER_NODE_CACHE``, else the extension's own user folder when
    installed, else ``$XDG_CACHE_HOME/seawater`` (``~/.cache/seawater``). None: no file."""
    import bpy

    if ENV in os.environ:
        return Path(os.environ[ENV]) if os.environ[ENV] else None
    extension = (__package__ or "").rpartition(".")[0]
    if extension.startswith("bl_ext."):
        return Path(bpy.utils.extension_path_user(extension, path="node-groups", create=True))
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "seawater"


def path() -> Path | None:
    where = folder()
    if where is None:
        return None
    return where / f"{_blender()}-{digest()}.blend"


def _blender() -> str:
    """This Blender build, as the file's name begins."""
    import bpy

    build = bpy.app.build_hash
    build = build.decode() if isinstance(build, bytes) else str(build)
    return "node-groups-" + ".".join(str(v) for v in bpy.app.version) + "-" + build


def ours(built_here=False):
    """This file's own groups of the library (none linked from another file); with
    ``built_here`` only those this very source built (no older group, none an artist edited
    and saved under another version of the add-on)."""
    import bpy

    groups = [g for g in bpy.data.node_groups if g.name.startswith(PREFIX) and g.library is None]
    return [g for g in groups if g.get(SOURCE_KEY) == digest()] if built_here else groups


def load() -> bool:
    """Append every group of the file, where there is one and this file has none of the library's
    groups yet; True where it did."""
    import bpy

    p = path()
    if p is None or not p.is_file() or ours():
        return False
    try:
        # The stubs type load() as returning None; it is a context manager.
        with bpy.data.libraries.load(str(p), link=False) as (src, dst):  # pyright: ignore[reportGeneralTypeIssues]
            dst.node_groups = [n for n in src.node_groups if n.startswith(PREFIX)]
    except OSError as err:  # a file another Blender could not finish: built from code instead
        print(f"seawater: warning: could not read the built node groups {p}: {err}", file=sys.stderr)
        return False
    for group in dst.node_groups:
        group.use_fake_user = False  # as a group built here: kept while something uses it
    return True


def store():
    """Write this file's groups of the library, for the next process. Written beside and then
    moved over the old file, so a reader never meets half a file."""
    import bpy

    p = path()
    groups = ours(built_here=True)
    if p is None or not groups:
        return
    tmp = None
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        # Hidden, so that no other writer's clean-up below takes it for an old file.
        fd, tmp = tempfile.mkstemp(prefix="." + p.stem, suffix=".blend", dir=p.parent)
        os.close(fd)
        bpy.data.libraries.write(tmp, set(groups), fake_user=True, compress=True)
        os.replace(tmp, p)
        for old in p.parent.glob(_blender() + "-*.blend"):  # this Blender's files of older sources
            if old != p:
                old.unlink(missing_ok=True)
    except OSError as err:  # a read-only home, a full disk: the next process builds again
        print(f"seawater: warning: could not keep the built node groups in {p.parent}: {err}", file=sys.stderr)
        if tmp is not None and os.path.exists(tmp):
            os.unlink(tmp)
