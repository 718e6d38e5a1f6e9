r"""Answers as plain data: what crosses between a learner's kernel and the grader.

A graded notebook's verdict is decided in a process that never ran the
learner's code (:mod:`rotlab.grading`). The learner's kernel only produces the
learner's answers: the values of the answer variables and what the learner's
functions return on the grader's inputs. They cross as JSON text, built here
from plain data only (numbers, strings, lists, tagged objects), never pickle
and never live objects, so that nothing the learner's code defines can run in
the grader.

:func:`encode` turns a value into JSON-ready data; :func:`decode` rebuilds an
equivalent value (numpy arrays keep their dtype and shape, a Quaternion comes
back as a Quaternion, an object of another type as a stand-in that names its
type). Functions do not cross: a callable is encoded by its name, and the
grader calls it through the kernel (:class:`rotlab.grading.judge.RemoteFunction`).

>>> import numpy as np
>>> bool(decode(encode(np.float32(0.3))) == np.float32(0.3))
True
>>> decode(encode((1, [2.5, "x"], {"A": None})))
(1, [2.5, 'x'], {'A': None})
>>> back = decode(encode(np.eye(2, dtype=np.float32)))
>>> back.dtype, back.shape
(dtype('float32'), (2, 2))
>>> decode(encode(...)) is Ellipsis
True
"""

from __future__ import annotations

import json
import math

import numpy as np

from rotlab import Quaternion

__all__ = ["encode", "decode", "dumps", "loads", "Opaque", "PlainDataError", "MAX_BYTES"]

#: The largest message that crosses (an answer of a few hundred numbers takes a few kB).
MAX_BYTES = 4_000_000
_MAX_DEPTH = 12
_MAX_ITEMS = 200_000


class PlainDataError(ValueError):
    """A value that cannot cross as plain data (too large, too deep), or a message that is not plain data."""


class Opaque:
    """A learner's object of a type the grader does not rebuild: it keeps the type's name only."""

    _rotlab_type = "object"
    _rotlab_module = ""

    def __repr__(self):
        return f"<{self._rotlab_module}.{type(self).__name__} object>"


_OPAQUE_TYPES: dict = {}


def _opaque_type(name: str, module: str, callable_: bool, is_exception: bool = False):
    key = (name, module, callable_, is_exception)
    if key not in _OPAQUE_TYPES:
        base = (Exception,) if is_exception else (Opaque,)
        ns = {"__module__": module, "_rotlab_type": name, "_rotlab_module": module}
        if callable_:
            def __call__(self, *args, **kwargs):
                raise TypeError(f"the grader does not call a {name} given as a value")
            ns["__call__"] = __call__
        _OPAQUE_TYPES[key] = type(name if name.isidentifier() else "Object", base, ns)
    return _OPAQUE_TYPES[key]


def _float(x: float):
    return x if math.isfinite(x) else {"t": "float", "v": repr(x)}


def encode(value, _depth=0, _count=None):
    """``value`` as JSON-ready plain data (see the module docstring)."""
    count = [0] if _count is None else _count
    count[0] += 1
    if count[0] > _MAX_ITEMS or _depth > _MAX_DEPTH:
        raise PlainDataError("the answer is too large or too deeply nested to grade")
    t = type(value)
    if value is None or t is bool or t is str:
        return value
    if t is int:
        return value
    if t is float:
        return _float(value)
    if value is Ellipsis:
        return {"t": "ellipsis"}
    if t is complex:
        return {"t": "complex", "re": _float(value.real), "im": _float(value.imag)}
    if t is list:
        return [encode(v, _depth + 1, count) for v in value]
    if t is tuple:
        return {"t": "tuple", "items": [encode(v, _depth + 1, count) for v in value]}
    if t is dict:
        return {"t": "dict", "items": [[encode(k, _depth + 1, count), encode(v, _depth + 1, count)]
                                       for k, v in value.items()]}
    if isinstance(value, np.ndarray) and t is np.ndarray:
        if value.size > _MAX_ITEMS:
            raise PlainDataError("the answer is too large to grade")
        count[0] += value.size
        if value.dtype.kind in "biuf":
            data = [_float(v) if isinstance(v, float) else v for v in value.ravel().tolist()]
        elif value.dtype.kind == "c":
            data = [encode(complex(v)) for v in value.ravel().tolist()]
        else:
            data = [encode(v, _depth + 1, count) for v in value.ravel().tolist()]
        return {"t": "ndarray", "dtype": value.dtype.str if value.dtype.kind != "O" else "object",
                "shape": list(value.shape), "data": data}
    if isinstance(value, np.generic) and type(value).__module__ == "numpy":
        item = value.item()
        return {"t": "npscalar", "dtype": value.dtype.str, "v": encode(item, _depth + 1, count)}
    if t is Quaternion:
        return {"t": "Quaternion", "array": encode(np.array(value.array), _depth + 1, count)}
    name = getattr(t, "__name__", "object")
    module = getattr(t, "__module__", "")
    return {"t": "object", "type": name if isinstance(name, str) else "object",
            "module": module if isinstance(module, str) else "", "callable": callable(value)}


def _num(x):
    if isinstance(x, dict) and x.get("t") == "float":
        return float(x["v"])
    return x


def decode(data, _depth=0):
    """The value that :func:`encode` gave ``data`` for (or an equivalent stand-in)."""
    if _depth > _MAX_DEPTH + 2:
        raise PlainDataError("message too deeply nested")
    if data is None or isinstance(data, (bool, int, float, str)):
        return data
    if isinstance(data, list):
        return [decode(v, _depth + 1) for v in data]
    if not isinstance(data, dict):
        raise PlainDataError(f"not plain data: {type(data).__name__}")
    tag = data.get("t")
    if tag == "float":
        return float(data["v"])
    if tag == "ellipsis":
        return ...
    if tag == "complex":
        return complex(_num(data["re"]), _num(data["im"]))
    if tag == "tuple":
        return tuple(decode(v, _depth + 1) for v in data["items"])
    if tag == "dict":
        out = {}
        for k, v in data["items"]:
            key = decode(k, _depth + 1)
            try:
                out[key] = decode(v, _depth + 1)
            except TypeError:  # an unhashable key (a list): the answer is not a plain dict then
                raise PlainDataError("a dict key that is not a number or string") from None
        return out
    if tag == "ndarray":
        shape = tuple(int(s) for s in data["shape"])
        if data["dtype"] == "object":
            arr = np.empty(len(data["data"]), dtype=object)
            for i, v in enumerate(data["data"]):
                arr[i] = decode(v, _depth + 1)
            return arr.reshape(shape)
        dtype = np.dtype(data["dtype"])
        values = [decode(v) if isinstance(v, dict) else v for v in data["data"]]
        return np.array(values, dtype=dtype).reshape(shape)
    if tag == "npscalar":
        return np.dtype(data["dtype"]).type(decode(data["v"], _depth + 1))
    if tag == "Quaternion":  # the grader's own class: the data are numbers only
        return Quaternion(decode(data["array"], _depth + 1))
    if tag == "object":
        return _opaque_type(str(data.get("type", "object")), str(data.get("module", "")),
                            bool(data.get("callable")))()
    raise PlainDataError(f"unknown tag {tag!r}")


def dumps(data) -> str:
    """JSON text of plain data (already encoded), refusing messages over :data:`MAX_BYTES`."""
    text = json.dumps(data, allow_nan=False, separators=(",", ":"))
    if len(text) > MAX_BYTES:
        raise PlainDataError("the answer is too large to grade")
    return text


def loads(text):
    """Plain data from JSON text (at most :data:`MAX_BYTES`; numbers, strings, lists and objects only)."""
    if not isinstance(text, str) or len(text) > MAX_BYTES:
        raise PlainDataError("message is not JSON text or is too large")
    return json.loads(text)


def exception_type(name: str, module: str):
    """The exception class to re-raise for a learner's exception ``module.name`` (builtins are themselves)."""
    import builtins

    if module == "builtins":
        obj = getattr(builtins, name, None)
        if isinstance(obj, type) and issubclass(obj, Exception):
            return obj
    return _opaque_type(name, module, False, is_exception=True)
