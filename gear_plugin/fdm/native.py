"""JSBSim property nodes read and written in one compiled call through JSBSim's own C++ accessors.

Through Python every property read is a Cython call and a boxed float (about 40-60 ns); a run reads
some 35 values a step and writes six forces. Here one numba loop calls, for each node,
``SGPropertyNode::getDoubleValue() const`` or ``SGPropertyNode::setDoubleValue(double)`` of
``jsbsim/_jsbsim.so`` directly, by their exported symbols (Itanium C++ ABI: the node is the first
argument): a few ns a value, and one call for the whole list (:class:`NodeReader`, :class:`NodeWriter`).

The node pointer is taken from the jsbsim package's ``FGPropertyNode`` (python/jsbsim.pyx.in of
JSBSim 1.3): a Cython object of PyObject_HEAD, Cython's method table pointer and its
``SGSharedPtr<SGPropertyNode>`` (one raw pointer), 32 bytes. :func:`node_addresses` checks that layout
before anything is called: the object size, the method-table word common to every node, the pointer
word equal for two wrappers of one property and different for two properties; :func:`native_nodes`
then reads each node both ways and compares. When a check fails (another jsbsim build), the symbols
are missing, or ``GEAR_PLUGIN_NO_JIT=1``, the same classes use the Python accessors: same values,
same bits, slower. JSBSim's ``FGFDMExec::Run`` stays a Python call (``fdm.run()``): it may raise a
C++ exception, which only the Cython wrapper turns into a Python one.
"""
from __future__ import annotations

import ctypes
from typing import Sequence

import numpy as np

from gear_plugin.jit import jit_enabled

_GET = "_ZNK14SGPropertyNode14getDoubleValueEv"    # double SGPropertyNode::getDoubleValue() const
_SET = "_ZN14SGPropertyNode14setDoubleValueEd"     # bool SGPropertyNode::setDoubleValue(double)
_OBJECT_SIZE = 32        # bytes: PyObject_HEAD (16), method table pointer, SGSharedPtr's pointer
_TABLE_AT, _POINTER_AT = 16, 24   # byte offsets of the two words in the object
_STATE: dict[str, object] = {}    # "symbols": (get, set) addresses or None, once per process


def _word(obj: object, at: int) -> int:
    """The machine word at byte offset ``at`` of the CPython object ``obj``."""
    return ctypes.c_uint64.from_address(id(obj) + at).value


def _symbols() -> tuple[int, int] | None:
    """The addresses of the two accessors in the loaded _jsbsim.so, or None if not exported."""
    if "symbols" not in _STATE:
        import jsbsim._jsbsim as module

        try:
            lib = ctypes.CDLL(module.__file__)
            _STATE["symbols"] = tuple(ctypes.cast(getattr(lib, s), ctypes.c_void_p).value for s in (_GET, _SET))
        except (OSError, AttributeError):
            _STATE["symbols"] = None
    return _STATE["symbols"]


def node_addresses(nodes: Sequence[object], again: Sequence[object]) -> list[int] | None:
    """The SGPropertyNode pointers of ``nodes`` (jsbsim FGPropertyNode objects), or None when the
    object layout is not the one described in the module docstring. ``again``: a second wrapper of
    each of the first two nodes' properties (``get_node`` called again), for the pointer checks."""
    if len(nodes) < 2 or len(again) != 2 or any(type(n).__basicsize__ != _OBJECT_SIZE for n in (*nodes, *again)):
        return None
    tables = {_word(n, _TABLE_AT) for n in (*nodes, *again)}
    pointers = [_word(n, _POINTER_AT) for n in nodes]
    same = all(_word(a, _POINTER_AT) == p for a, p in zip(again, pointers))
    if len(tables) != 1 or not same or pointers[0] == pointers[1] or 0 in pointers:
        return None
    return pointers


try:   # numba is a dependency; without it (or with GEAR_PLUGIN_NO_JIT=1) the Python accessors serve
    from llvmlite import ir
    from numba import njit, types
    from numba.extending import intrinsic

    _VOID_P = ir.IntType(8).as_pointer()

    @intrinsic
    def _get_double(typingctx, fn, node):
        """``(*fn)(node)``: double getDoubleValue(const SGPropertyNode*), both given as addresses."""
        def codegen(context, builder, signature, args):
            fnty = ir.FunctionType(ir.DoubleType(), [_VOID_P])
            return builder.call(builder.inttoptr(args[0], fnty.as_pointer()), [builder.inttoptr(args[1], _VOID_P)])
        return types.float64(types.uint64, types.uint64), codegen

    @intrinsic
    def _set_double(typingctx, fn, node, value):
        """``(*fn)(node, value)``: bool setDoubleValue(SGPropertyNode*, double), its result dropped."""
        def codegen(context, builder, signature, args):
            fnty = ir.FunctionType(ir.IntType(8), [_VOID_P, ir.DoubleType()])
            builder.call(builder.inttoptr(args[0], fnty.as_pointer()), [builder.inttoptr(args[1], _VOID_P), args[2]])
            return context.get_dummy_value()
        return types.none(types.uint64, types.uint64, types.float64), codegen

    @njit(cache=True, _nrt=False)
    def _read(plan, out):
        """out[i] = node i's value; plan = [getDoubleValue's address, node addresses...]."""
        fn = plan[0]
        for i in range(plan.size - 1):
            out[i] = _get_double(fn, plan[i + 1])

    @njit(cache=True, _nrt=False)
    def _write(plan, values):
        """Node i's value = values[i]; plan = [setDoubleValue's address, node addresses...]."""
        fn = plan[0]
        for i in range(plan.size - 1):
            _set_double(fn, plan[i + 1], values[i])

    HAVE_NATIVE = True
except ImportError:  # pragma: no cover
    HAVE_NATIVE = False


def _read_python(getters: Sequence, out: np.ndarray) -> None:
    """The Python path of a read: out[i] = getters[i]()."""
    for i, get in enumerate(getters):
        out[i] = get()


def _write_python(setters: Sequence, values: np.ndarray) -> None:
    """The Python path of a write: setters[i](values[i])."""
    for set_value, value in zip(setters, values.tolist()):
        set_value(value)


def native_nodes(nodes: Sequence[object], again: Sequence[object]) -> tuple[int, int, list[int]] | None:
    """(get address, set address, node addresses) when compiled access is possible for ``nodes``
    and every node reads the same natively as through ``get_double_value()``; else None."""
    symbols = _symbols() if HAVE_NATIVE and jit_enabled() else None
    addresses = node_addresses(nodes, again) if symbols else None
    if addresses is None:
        return None
    values = np.empty(len(nodes))
    _read(np.array([symbols[0], *addresses], dtype=np.uint64), values)
    expected = np.array([n.get_double_value() for n in nodes])
    if not np.array_equal(values, expected, equal_nan=True):
        return None
    return symbols[0], symbols[1], addresses


class _Nodes:
    """The nodes of ``paths`` (``props``: the run's :class:`gear_plugin.fdm.model.Props`), kept alive
    while their addresses are used; :attr:`native`: :func:`native_nodes` of them."""

    def __init__(self, props, paths: Sequence[str], create: bool = False):
        self.nodes = [props.node(path, create) for path in paths]
        again = [props.wrapper(path) for path in paths[:2]]
        self.native = native_nodes(self.nodes, again) if len(set(paths)) == len(paths) else None


class NodeReader(_Nodes):
    """``read(plan, out)`` fills out[:n] with the values of the n nodes of ``paths`` (raw JSBSim
    units), in one compiled call when :func:`native_nodes` allows it; :attr:`read` and :attr:`plan` are
    bound once, so that a step calls ``read(plan, row)`` with nothing looked up."""

    def __init__(self, props, paths: Sequence[str]):
        super().__init__(props, paths)
        if self.native is not None:
            self.read, self.plan = _read, np.array([self.native[0], *self.native[2]], dtype=np.uint64)
        else:
            self.read, self.plan = _read_python, [n.get_double_value for n in self.nodes]


class NodeWriter(_Nodes):
    """``write(plan, values)`` sets the n nodes of ``paths`` (made if missing) to values[:n] (float64),
    in one compiled call when :func:`native_nodes` allows it."""

    def __init__(self, props, paths: Sequence[str]):
        super().__init__(props, paths, create=True)
        if self.native is not None:
            self.write, self.plan = _write, np.array([self.native[1], *self.native[2]], dtype=np.uint64)
        else:
            self.write, self.plan = _write_python, [n.set_double_value for n in self.nodes]
