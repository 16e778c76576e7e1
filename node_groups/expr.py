# SPDX-License-Identifier: GPL-3.0-or-later
"""Write a formula once; evaluate it in numpy or build it as nodes.

A formula is a plain Python function of its inputs that only uses arithmetic operators and
the functions of this module (``sqrt``, ``dot``, ``scale``...). Called with numpy arrays it
computes numbers (floats are arrays of shape ``(...)``, vectors of shape ``(..., 3)``).
Called with :class:`Sock` values it adds Math / Vector Math nodes to a node tree, so the
node group and the numpy reference are the same source text.

This module imports no ``bpy``: node creation goes through the tree object handed in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import bpy

# What a formula function returns: a numpy array when called with numbers, a Sock when called
# with sockets. The type checker cannot follow that switch, so it is left open.
Value = Any

# --------------------------------------------------------------------------------------
# Node-side values


@dataclass
class Builder:
    """Adds nodes to one node tree and lays them out left to right by dependency depth."""

    tree: bpy.types.NodeTree
    x0: float = 0.0
    depth_of: dict = field(default_factory=dict)
    rows: dict = field(default_factory=dict)

    def node(self, idname, *, depth=0, **props) -> Any:
        # Any: the node's class depends on idname (the API stubs type every new node as Node).
        n = self.tree.nodes.new(idname)
        for k, v in props.items():
            setattr(n, k, v)
        row = self.rows.get(depth, 0)
        self.rows[depth] = row + 1
        n.location = (self.x0 + 200.0 * depth, -180.0 * row)
        self.depth_of[n.name] = depth
        return n

    def link(self, out_socket, in_socket):
        self.tree.links.new(out_socket, in_socket)

    def depth(self, *values):
        d = 0
        for v in values:
            if isinstance(v, Sock):
                d = max(d, self.depth_of.get(v.socket.node.name, 0))
        return d + 1


def input_socket(node, identifier):
    """A node's input by identifier: Math, Mix and Mix Shader repeat socket names."""
    for s in node.inputs:
        if s.identifier == identifier:
            return s
    raise KeyError(f"{node.bl_idname} has no input {identifier!r}")


def output_socket(node, identifier):
    for s in node.outputs:
        if s.identifier == identifier:
            return s
    raise KeyError(f"{node.bl_idname} has no output {identifier!r}")


class Sock:
    """An output socket of a tree under construction (a float or a 3-vector)."""

    __array_priority__ = 1000  # numpy scalars defer to our reflected operators

    def __init__(self, builder: Builder, socket, vector: bool = False):
        self.b = builder
        self.socket = socket
        self.vector = vector

    # arithmetic ---------------------------------------------------------------------
    def __add__(self, o):
        return _binary("ADD", self, o)

    def __radd__(self, o):
        return _binary("ADD", o, self)

    def __sub__(self, o):
        return _binary("SUBTRACT", self, o)

    def __rsub__(self, o):
        return _binary("SUBTRACT", o, self)

    def __mul__(self, o):
        return _binary("MULTIPLY", self, o)

    def __rmul__(self, o):
        return _binary("MULTIPLY", o, self)

    def __truediv__(self, o):
        return _binary("DIVIDE", self, o)

    def __rtruediv__(self, o):
        return _binary("DIVIDE", o, self)

    def __pow__(self, o):
        return _binary("POWER", self, o)

    def __neg__(self):
        return _binary("MULTIPLY", self, -1.0)


def _set_float(socket, value):
    socket.default_value = float(value)


def _set_vector(socket, value):
    socket.default_value = tuple(float(c) for c in value)


def _math(b: Builder, op, *args):
    n = b.node("ShaderNodeMath", depth=b.depth(*args), operation=op)
    for ident, a in zip(("Value", "Value_001", "Value_002"), args, strict=False):  # unary ops use fewer
        s = input_socket(n, ident)
        if isinstance(a, Sock):
            if a.vector:
                raise TypeError(f"math {op} needs floats, got a vector")
            b.link(a.socket, s)
        else:
            _set_float(s, a)
    return Sock(b, output_socket(n, "Value"))


def _vmath(b: Builder, op, *args, out="Vector"):
    n = b.node("ShaderNodeVectorMath", depth=b.depth(*args), operation=op)
    slots = ("Vector", "Vector_001", "Vector_002")
    vi = 0
    for a in args:
        is_vec = (isinstance(a, Sock) and a.vector) or (not isinstance(a, Sock) and np.ndim(a) == 1)
        if op == "SCALE" and not is_vec:  # the float of a SCALE goes to its own socket
            s = input_socket(n, "Scale")
        else:
            s = input_socket(n, slots[vi])
            vi += 1
        if isinstance(a, Sock):
            b.link(a.socket, s)
        elif is_vec:
            _set_vector(s, a)
        else:
            _set_float(s, a)
    return Sock(b, output_socket(n, out), vector=(out == "Vector"))


def _binary(op, a, c) -> Value:
    b = a.b if isinstance(a, Sock) else c.b
    av = (isinstance(a, Sock) and a.vector) or (not isinstance(a, Sock) and np.ndim(a) == 1)
    cv = (isinstance(c, Sock) and c.vector) or (not isinstance(c, Sock) and np.ndim(c) == 1)
    if not (av or cv):
        return _math(b, op, a, c)
    if (av and cv) or op in ("ADD", "SUBTRACT"):
        return _vmath(b, op, a, c)
    if op == "MULTIPLY":
        return _vmath(b, "SCALE", a, c)
    raise TypeError(f"{op} of a vector by a float: use scale()")


def _is_node(*args):
    return any(isinstance(a, Sock) for a in args)


def _builder(*args) -> Builder:
    return next(a.b for a in args if isinstance(a, Sock))


# --------------------------------------------------------------------------------------
# Functions that work on both backends


def sqrt(x) -> Value:
    return _math(x.b, "SQRT", x) if _is_node(x) else np.sqrt(x)


def exp(x) -> Value:
    return _math(x.b, "EXPONENT", x) if _is_node(x) else np.exp(x)


def sin(x) -> Value:
    return _math(x.b, "SINE", x) if _is_node(x) else np.sin(x)


def cos(x) -> Value:
    return _math(x.b, "COSINE", x) if _is_node(x) else np.cos(x)


def atan2(y, x) -> Value:
    """The angle of (x, y), -pi..pi (Math ARCTAN2 takes y first, as numpy does)."""
    return _math(_builder(y, x), "ARCTAN2", y, x) if _is_node(y, x) else np.arctan2(y, x)


def muladd(a, c, d) -> Value:
    """a * c + d in one node (Math MULTIPLY_ADD): one pass over a field instead of two."""
    return _math(_builder(a, c, d), "MULTIPLY_ADD", a, c, d) if _is_node(a, c, d) else a * c + d


def _any_vector(*args):
    return any(isinstance(a, Sock) and a.vector for a in args)


def _elementwise(op, *args):
    """A Math node, or the Vector Math node of the same operation where an argument is a vector
    (per component: one node for three values)."""
    b = _builder(*args)
    return _vmath(b, op, *args) if _any_vector(*args) else _math(b, op, *args)


def minimum(a, c) -> Value:
    return _elementwise("MINIMUM", a, c) if _is_node(a, c) else np.minimum(a, c)


def maximum(a, c) -> Value:
    return _elementwise("MAXIMUM", a, c) if _is_node(a, c) else np.maximum(a, c)


def clamp(x, lo, hi) -> Value:
    return minimum(maximum(x, lo), hi)


def smoothstep(lo, hi, x) -> Value:
    """0 below lo, 1 above hi, t^2 (3 - 2t) between (t = (x - lo) / (hi - lo)): one Map Range
    node (Smooth Step) instead of the six Math nodes of the polynomial, per evaluation."""
    if not _is_node(lo, hi, x):
        t = np.clip((x - lo) / (hi - lo), 0.0, 1.0)
        return t * t * (3.0 - 2.0 * t)
    b = _builder(lo, hi, x)
    n = b.node("ShaderNodeMapRange", depth=b.depth(lo, hi, x), data_type="FLOAT", interpolation_type="SMOOTHSTEP")
    for ident, a in (("Value", x), ("From Min", lo), ("From Max", hi)):
        s = input_socket(n, ident)
        if isinstance(a, Sock):
            b.link(a.socket, s)
        else:
            _set_float(s, a)
    return Sock(b, output_socket(n, "Result"))


def greater(a, c) -> Value:
    """1.0 where a > c, else 0.0."""
    if _is_node(a, c):
        return _math(_builder(a, c), "GREATER_THAN", a, c)
    dt = np.result_type(a, c)
    return (np.asarray(a) > c).astype(dt if dt.kind == "f" else np.float64)  # float32 stays float32


def safe_div(a, c) -> Value:
    """a / c, 0 where c == 0 (matches Blender's Math DIVIDE)."""
    if _is_node(a, c):
        return a / c
    a, c = np.broadcast_arrays(np.asarray(a, np.float64), np.asarray(c, np.float64))
    out = np.zeros_like(a)
    np.divide(a, c, out=out, where=(c != 0))
    return out


def dot(u, v) -> Value:
    if _is_node(u, v):
        return _vmath(_builder(u, v), "DOT_PRODUCT", u, v, out="Value")
    return np.einsum("...i,...i->...", u, v)  # no (N, 3) temporary


def scale(v, s) -> Value:
    """A vector times a float."""
    if _is_node(v, s):
        return _vmath(_builder(v, s), "SCALE", v, s)
    return np.asarray(v) * np.asarray(s)[..., None]


def normalize(v) -> Value:
    if _is_node(v):
        return _vmath(v.b, "NORMALIZE", v)
    v = np.asarray(v, np.float64)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros_like(v), where=(n != 0))


def floor(x) -> Value:
    return _elementwise("FLOOR", x) if _is_node(x) else np.floor(x)


def ceil(x) -> Value:
    return _elementwise("CEIL", x) if _is_node(x) else np.ceil(x)


def absolute(x) -> Value:
    return _math(x.b, "ABSOLUTE", x) if _is_node(x) else np.abs(x)


def log2(x) -> Value:
    return _math(x.b, "LOGARITHM", x, 2.0) if _is_node(x) else np.log2(x)


def exp2(x) -> Value:
    """2 ** x (Math POWER with base 2)."""
    return _math(x.b, "POWER", 2.0, x) if _is_node(x) else np.exp2(x)


def equal(a, c) -> Value:
    """1.0 where a and c differ by less than 0.5 (integers stored as floats), else 0.0."""
    if _is_node(a, c):
        return _math(_builder(a, c), "COMPARE", a, c, 0.5)
    return (np.abs(np.asarray(a, np.float64) - c) < 0.5).astype(np.float64)


def vexp(v) -> Value:
    """Component-wise exp of a vector (Beer-Lambert per RGB channel)."""
    if not _is_node(v):
        return np.exp(np.asarray(v, np.float64))
    b = v.b
    sep = b.node("ShaderNodeSeparateXYZ", depth=b.depth(v))
    b.link(v.socket, input_socket(sep, "Vector"))
    comb = b.node("ShaderNodeCombineXYZ", depth=b.depth(v) + 2)
    for axis in "XYZ":
        e = exp(Sock(b, output_socket(sep, axis)))
        b.link(e.socket, input_socket(comb, axis))
    return Sock(b, output_socket(comb, "Vector"), vector=True)


def splat(x) -> Value:
    """A float repeated into a vector."""
    if not _is_node(x):
        x = np.asarray(x, np.float64)
        return np.stack([x, x, x], axis=-1)
    b = x.b
    comb = b.node("ShaderNodeCombineXYZ", depth=b.depth(x))
    for axis in "XYZ":
        b.link(x.socket, input_socket(comb, axis))
    return Sock(b, output_socket(comb, "Vector"), vector=True)


def vmuladd(a, c, d) -> Value:
    """a * c + d per component of vectors, in one node (Vector Math MULTIPLY_ADD)."""
    return _vmath(_builder(a, c, d), "MULTIPLY_ADD", a, c, d) if _is_node(a, c, d) else a * c + d


def vsin(v) -> Value:
    """Component-wise sine of a vector: three waves' phases in one node."""
    return _vmath(v.b, "SINE", v) if _is_node(v) else np.sin(v)


def vsmoothstep(lo, hi, x) -> Value:
    """smoothstep per component of the vector x, between the per-component bounds lo and hi:
    one Map Range node (vector, Smooth Step)."""
    if not _is_node(lo, hi, x):
        t = np.clip((np.asarray(x) - lo) / (np.asarray(hi) - lo), 0.0, 1.0)
        return t * t * (3.0 - 2.0 * t)
    b = _builder(lo, hi, x)
    n = b.node(
        "ShaderNodeMapRange", depth=b.depth(lo, hi, x), data_type="FLOAT_VECTOR", interpolation_type="SMOOTHSTEP"
    )
    for ident, a in (("Vector", x), ("From_Min_FLOAT3", lo), ("From_Max_FLOAT3", hi)):
        if isinstance(a, Sock):
            b.link(a.socket, input_socket(n, ident))
        else:
            _set_vector(input_socket(n, ident), a)
    _set_vector(input_socket(n, "To_Min_FLOAT3"), (0.0, 0.0, 0.0))
    _set_vector(input_socket(n, "To_Max_FLOAT3"), (1.0, 1.0, 1.0))
    return Sock(b, output_socket(n, "Vector"), vector=True)


def combine(x, y, z) -> Value:
    """The vector (x, y, z) of three floats."""
    if not _is_node(x, y, z):
        return np.stack(np.broadcast_arrays(*(np.asarray(c, np.float64) for c in (x, y, z))), axis=-1)
    b = _builder(x, y, z)
    comb = b.node("ShaderNodeCombineXYZ", depth=b.depth(x, y, z))
    for axis, c in zip("XYZ", (x, y, z), strict=True):
        if isinstance(c, Sock):
            b.link(c.socket, input_socket(comb, axis))
        else:
            _set_float(input_socket(comb, axis), c)
    return Sock(b, output_socket(comb, "Vector"), vector=True)


def swap_xy(v) -> Value:
    """The vector (y, x, 0) of v = (x, y, z)."""
    if not _is_node(v):
        v = np.asarray(v, np.float64)
        return np.stack([v[..., 1], v[..., 0], np.zeros_like(v[..., 0])], axis=-1)
    b = v.b
    sep = b.node("ShaderNodeSeparateXYZ", depth=b.depth(v))
    b.link(v.socket, input_socket(sep, "Vector"))
    return combine(Sock(b, output_socket(sep, "Y")), Sock(b, output_socket(sep, "X")), 0.0)


def mix(a, c, t) -> Value:
    """Floats: a where t = 0, c where t = 1."""
    return a * (1.0 - t) + c * t


def vmix(a, c, t) -> Value:
    """Vectors: a where t = 0, c where t = 1 (t a float)."""
    return scale(a, 1.0 - t) + scale(c, t)


PI = math.pi
