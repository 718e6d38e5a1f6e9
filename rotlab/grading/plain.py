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
import re

import numpy as np

from rotlab import Quaternion

__all__ = ["encode", "decode", "dumps", "loads", "Opaque", "PlainDataError", "MAX_BYTES", "MAX_STR"]

#: The largest message that crosses (an answer of a few hundred numbers takes a few kB).
MAX_BYTES = 2_000_000
#: The longest string in an answer (an Euler sequence, a class name, an exception's message).
MAX_STR = 4096
_MAX_DEPTH = 12
#: Values in one message, array elements included (a JSON text of MAX_BYTES has at most this many of any size).
_MAX_ITEMS = 50_000
#: The dtypes an array or a numpy scalar crosses with: booleans and numbers of at most 16 bytes
#: (``<f8``, ``|b1``, ``<c16``), never strings, records or sub-arrays (``<U100000000`` is 400 MB per element).
_NUMERIC_DTYPE = re.compile(r"[<>|=]?(b1|[iu](1|2|4|8)|f(2|4|8|16)|c(8|16))")
#: Distinct type names an answer's stand-ins may bring (each is a class made in the grader's process).
_MAX_OPAQUE_TYPES = 256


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
    if key not in _OPAQUE_TYPES and len(_OPAQUE_TYPES) >= _MAX_OPAQUE_TYPES:
        name, module = "Object", ""  # past the cap, one stand-in type for the rest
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
        if value.dtype.kind in "biuf" and _NUMERIC_DTYPE.fullmatch(value.dtype.str):
            data = [_float(v) if isinstance(v, float) else v for v in value.ravel().tolist()]
            dtype = value.dtype.str
        elif value.dtype.kind == "c":
            data = [encode(complex(v)) for v in value.ravel().tolist()]
            dtype = value.dtype.str if _NUMERIC_DTYPE.fullmatch(value.dtype.str) else "<c16"
        else:  # strings, dates, objects: an object array of their items, each crossing as itself
            data = [encode(v, _depth + 1, count) for v in value.ravel().tolist()]
            dtype = "object"
        return {"t": "ndarray", "dtype": dtype, "shape": list(value.shape), "data": data}
    if isinstance(value, np.generic) and type(value).__module__ == "numpy":
        item = value.item()
        if not _NUMERIC_DTYPE.fullmatch(value.dtype.str):  # np.str_, np.datetime64, np.longcomplex: the item
            return encode(item if not isinstance(item, complex) else complex(item), _depth + 1, count)
        return {"t": "npscalar", "dtype": value.dtype.str, "v": encode(item, _depth + 1, count)}
    if t is Quaternion:
        return {"t": "Quaternion", "array": encode(np.array(value.array), _depth + 1, count)}
    name = getattr(t, "__name__", "object")
    module = getattr(t, "__module__", "")
    return {"t": "object", "type": name if isinstance(name, str) else "object",
            "module": module if isinstance(module, str) else "", "callable": callable(value)}


def decode(data):
    """The value that :func:`encode` gave ``data`` for (or an equivalent stand-in).

    Only what an answer can be is rebuilt: numbers, booleans, strings of at most :data:`MAX_STR`
    characters, lists, tuples and dicts of those, numpy arrays and scalars of a numeric dtype of at
    most 16 bytes (and object arrays of the same), Quaternions and stand-ins for other objects; at
    most ``_MAX_ITEMS`` values in all, nested at most ``_MAX_DEPTH`` deep. Anything else raises
    :class:`PlainDataError`, ``MemoryError`` and ``RecursionError`` included: the grader reads data
    the learner's kernel may have written, and never builds more than that data holds.

    >>> decode({"t": "ndarray", "dtype": "<U100000000", "shape": [1], "data": ["a"]})
    Traceback (most recent call last):
    ...
    rotlab.grading.plain.PlainDataError: an array of dtype '<U100000000' (an answer's arrays hold numbers)
    """
    try:
        return _decode(data, 0, [0])
    except PlainDataError:
        raise
    except (RecursionError, MemoryError) as exc:
        raise PlainDataError(f"the answer is too large or too deeply nested to read ({type(exc).__name__})") from None
    except (KeyError, IndexError, TypeError, ValueError, AttributeError, OverflowError) as exc:
        raise PlainDataError(f"a malformed answer ({type(exc).__name__}: {str(exc)[:200]})") from None


def _count(budget, n=1):
    budget[0] += n
    if budget[0] > _MAX_ITEMS:
        raise PlainDataError(f"the answer holds more than {_MAX_ITEMS} values")


def _number(data):
    """A bool, int or float, or a tagged nan or inf: a number's part (counted by whoever holds it)."""
    if isinstance(data, dict) and data.get("t") == "float":
        if data.get("v") not in ("nan", "inf", "-inf"):
            raise PlainDataError("a tagged float that is not nan or inf")
        return float(data["v"])
    if isinstance(data, (bool, float)) or (isinstance(data, int) and data.bit_length() <= 64):
        return data
    raise PlainDataError(f"a number expected, not {type(data).__name__}")


def _scalar(data, budget):
    """A number, a boolean, or a tagged float or complex: what an array element or a numpy scalar holds (one value)."""
    _count(budget)
    if isinstance(data, dict) and data.get("t") == "complex":
        return complex(_number(data["re"]), _number(data["im"]))
    return _number(data)


def _dtype(text):
    if not isinstance(text, str) or not _NUMERIC_DTYPE.fullmatch(text):
        raise PlainDataError(f"an array of dtype {str(text)[:40]!r} (an answer's arrays hold numbers)")
    return np.dtype(text)


def _shape(shape, size):
    if not isinstance(shape, list) or len(shape) > 32 or not all(type(n) is int and 0 <= n <= _MAX_ITEMS for n in shape):
        raise PlainDataError("an array of a malformed shape")
    if math.prod(shape) != size:
        raise PlainDataError(f"an array of shape {tuple(shape)} with {size} values")
    return tuple(shape)


def _decode(data, depth, budget):
    if depth > _MAX_DEPTH + 2:
        raise PlainDataError("the answer is nested too deeply")
    _count(budget)
    if data is None or isinstance(data, (bool, float)):
        return data
    if isinstance(data, int):
        if data.bit_length() > 64:
            raise PlainDataError("an integer of more than 64 bits")
        return data
    if isinstance(data, str):
        if len(data) > MAX_STR:
            raise PlainDataError(f"a string of more than {MAX_STR} characters")
        return data
    if isinstance(data, list):
        return [_decode(v, depth + 1, budget) for v in data]
    if not isinstance(data, dict):
        raise PlainDataError(f"not plain data: {type(data).__name__}")
    tag = data.get("t")
    if tag == "float":
        if data.get("v") not in ("nan", "inf", "-inf"):
            raise PlainDataError("a tagged float that is not nan or inf")
        return float(data["v"])
    if tag == "ellipsis":
        return ...
    if tag == "complex":
        return complex(_number(data["re"]), _number(data["im"]))
    if tag == "tuple":
        items = data["items"]
        if not isinstance(items, list):
            raise PlainDataError("a malformed tuple")
        return tuple(_decode(v, depth + 1, budget) for v in items)
    if tag == "dict":
        out = {}
        items = data["items"]
        if not isinstance(items, list):
            raise PlainDataError("a malformed dict")
        for pair in items:
            if not (isinstance(pair, list) and len(pair) == 2):
                raise PlainDataError("a malformed dict")
            key = _decode(pair[0], depth + 1, budget)
            try:
                out[key] = _decode(pair[1], depth + 1, budget)
            except TypeError:  # an unhashable key (a list): the answer is not a plain dict then
                raise PlainDataError("a dict key that is not a number or string") from None
        return out
    if tag == "ndarray":
        values = data["data"]
        if not isinstance(values, list) or len(values) > _MAX_ITEMS:
            raise PlainDataError(f"an array of more than {_MAX_ITEMS} values")
        shape = _shape(data["shape"], len(values))
        if data["dtype"] == "object":
            arr = np.empty(len(values), dtype=object)
            for i, v in enumerate(values):
                arr[i] = _decode(v, depth + 1, budget)
            return arr.reshape(shape)
        dtype = _dtype(data["dtype"])
        return np.array([_scalar(v, budget) for v in values], dtype=dtype).reshape(shape)
    if tag == "npscalar":
        return _dtype(data["dtype"]).type(_scalar(data["v"], budget))
    if tag == "Quaternion":  # the grader's own class: the data are numbers only
        array = _decode(data["array"], depth + 1, budget)
        if not (isinstance(array, np.ndarray) and array.dtype.kind in "biuf" and array.shape == (4,)):
            raise PlainDataError("a Quaternion of other than four numbers")
        return Quaternion(array)
    if tag == "object":
        name, module = data.get("type", "object"), data.get("module", "")
        if not (isinstance(name, str) and isinstance(module, str) and len(name) <= 200 and len(module) <= 200):
            raise PlainDataError("a stand-in of a malformed type name")
        return _opaque_type(name, module, bool(data.get("callable")))()
    raise PlainDataError(f"unknown tag {str(tag)[:40]!r}")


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
    # Each "[" or "{" becomes a Python list or dict (56+ bytes for 1 byte of text): count them before parsing.
    if text.count("[") + text.count("{") > _MAX_ITEMS:
        raise PlainDataError(f"message with more than {_MAX_ITEMS} lists and objects")
    try:
        return json.loads(text)
    except (RecursionError, MemoryError) as exc:
        raise PlainDataError(f"message too large or too deeply nested to read ({type(exc).__name__})") from None


def exception_type(name: str, module: str):
    """The exception class to re-raise for a learner's exception ``module.name`` (builtins are themselves)."""
    import builtins

    if module == "builtins":
        obj = getattr(builtins, name, None)
        if isinstance(obj, type) and issubclass(obj, Exception):
            return obj
    return _opaque_type(name, module, False, is_exception=True)
