# SPDX-License-Identifier: GPL-3.0-or-later
"""Node groups built from formulas: get-or-create by name, versioned, sockets by name.

A :class:`Formula` wraps a function of :mod:`node_groups.expr` values. Called with numpy
values it evaluates; called with node sockets it instantiates its node group (building it
on first use, or rebuilding it in place when the stored version is older), so a formula
used inside another group becomes a group node rather than a copy of its nodes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

from . import expr, prebuilt

VERSION_KEY = "seawater_version"
TreeType = Literal["ShaderNodeTree", "GeometryNodeTree"]

_GROUP_NODE = {"ShaderNodeTree": "ShaderNodeGroup", "GeometryNodeTree": "GeometryNodeGroup"}
_SOCKET = {
    "FLOAT": "NodeSocketFloat",
    "VECTOR": "NodeSocketVector",
    "GEOMETRY": "NodeSocketGeometry",
    "INT": "NodeSocketInt",
    "BOOL": "NodeSocketBool",
    "COLOR": "NodeSocketColor",
    "SHADER": "NodeSocketShader",
    "MATERIAL": "NodeSocketMaterial",
    "OBJECT": "NodeSocketObject",
    "COLLECTION": "NodeSocketCollection",
}


def local_tree(name: str):
    """This file's own node group called ``name`` (never one linked from a library), or None."""
    import bpy

    return bpy.data.node_groups.get((name, None))


def ensure_tree(name: str, tree_type: TreeType, version: int, inputs, outputs, build):
    """The node group called ``name``, built by ``build(tree)`` when missing or older than
    ``version``, with exactly the sockets ``inputs`` and ``outputs`` (see add_interface).

    Rebuilding happens in place, so every user of the group (modifiers, materials, other
    groups) keeps pointing at it and no ``.001`` copy appears. The version is written only
    after the build succeeded, so a failed build is tried again rather than taken as current.
    A group linked from a library is never touched: this file gets its own.
    """
    import bpy

    tree = local_tree(name)
    if tree is None and prebuilt.load():  # a fresh file: the groups as the last build left them
        tree = local_tree(name)
    if tree is not None and tree.bl_idname != tree_type:
        raise ValueError(f"node group {name!r} exists but is a {tree.bl_idname}, not a {tree_type}")
    if tree is not None and tree.get(VERSION_KEY, 0) >= version:
        return tree
    if tree is None:
        tree = bpy.data.node_groups.new(name, tree_type)
    tree.nodes.clear()  # the interface is reconciled by add_interface, keeping socket identities
    if VERSION_KEY in tree:
        del tree[VERSION_KEY]
    global _building
    _building += 1
    try:
        add_interface(tree, inputs, outputs)
        build(tree)
    finally:
        _building -= 1
    tree[VERSION_KEY] = version
    tree[prebuilt.SOURCE_KEY] = prebuilt.digest()
    if not _building:  # the outermost build (a group's build ensures its subgroups) is done
        prebuilt.store()
    return tree


_building = 0  # builds under way: ensure_tree nests


def add_interface(tree, inputs, outputs):
    """Make the group's sockets exactly these; ``inputs`` rows are (name, kind, default[, min, max]).

    Sockets that already exist with the same name and type are kept (with their identifiers),
    so modifiers and materials using a rebuilt group keep their values and links.
    """
    wanted = [(row, "INPUT") for row in inputs] + [((name, kind, None), "OUTPUT") for name, kind in outputs]
    existing = {(i.name, i.in_out, i.socket_type): i for i in tree.interface.items_tree if i.item_type == "SOCKET"}
    keep = []
    for row, in_out in wanted:
        name, kind, default = row[:3]
        s = existing.pop((name, in_out, _SOCKET[kind]), None)
        if s is None:
            s = tree.interface.new_socket(name, in_out=in_out, socket_type=_SOCKET[kind])
        if default is not None:
            s.default_value = default
        if len(row) > 3:
            s.min_value, s.max_value = row[3], row[4]
        keep.append(s)
    for s in existing.values():
        tree.interface.remove(s)
    # Declared order, outputs first as Blender keeps them (the geometry input must lead its kind).
    ordered = [s for s in keep if s.in_out == "OUTPUT"] + [s for s in keep if s.in_out == "INPUT"]
    for i, s in enumerate(ordered):
        tree.interface.move(s, i)


def socket_identifier(tree, name: str, in_out: str = "INPUT") -> str:
    """The identifier of a group socket found by name (for modifier keys, say)."""
    for item in tree.interface.items_tree:
        if item.item_type == "SOCKET" and item.in_out == in_out and item.name == name:
            return item.identifier
    raise KeyError(f"node group {tree.name!r} has no {in_out.lower()} socket {name!r}")


@dataclass(frozen=True)
class Formula:
    fn: Callable[..., Any]
    name: str
    tree_type: TreeType
    inputs: tuple  # (name, "FLOAT" | "VECTOR", default)
    outputs: tuple  # (name, "FLOAT" | "VECTOR")
    version: int = 1

    def __call__(self, *args) -> Any:
        if not expr._is_node(*args):
            return self.fn(*args)
        b = expr._builder(*args)
        group = self.ensure()
        node = b.node(_GROUP_NODE[self.tree_type], depth=b.depth(*args), node_tree=group)
        for (name, kind, _default), value in zip(self.inputs, args, strict=True):
            sock = node.inputs[name]
            if isinstance(value, expr.Sock):
                b.link(value.socket, sock)
            elif kind == "VECTOR":
                sock.default_value = tuple(float(c) for c in value)
            else:
                sock.default_value = float(value)
        outs = tuple(expr.Sock(b, node.outputs[n], vector=(k == "VECTOR")) for n, k in self.outputs)
        return outs[0] if len(outs) == 1 else outs

    def ensure(self):
        return ensure_tree(self.name, self.tree_type, self.version, self.inputs, self.outputs, self._build)

    def _build(self, tree):
        b = expr.Builder(tree, x0=200.0)
        gin = b.node("NodeGroupInput", depth=0)
        args = [expr.Sock(b, gin.outputs[n], vector=(k == "VECTOR")) for n, k, _ in self.inputs]
        res = self.fn(*args)
        res = res if isinstance(res, tuple) else (res,)
        gout = b.node("NodeGroupOutput", depth=max(b.depth_of.values()) + 1)
        for (n, _k), r in zip(self.outputs, res, strict=True):
            if isinstance(r, expr.Sock):
                b.link(r.socket, gout.inputs[n])
            else:
                gout.inputs[n].default_value = r


def formula(name, tree_type, inputs, outputs, version=1):
    """Decorator: turn a function of expr values into a :class:`Formula`."""

    def wrap(fn):
        f = Formula(fn, name, tree_type, tuple(inputs), tuple(outputs), version)
        return f

    return wrap
