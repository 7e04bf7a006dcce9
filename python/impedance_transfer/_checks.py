"""Argument checks of the Python layer: one place that turns a bad scalar or array into a
ValueError / TypeError naming the argument and the value.

Every public function checks its scalar and size arguments with these before any work starts,
so that an argument of the wrong type never escapes as an ``OverflowError``, an ``IndexError``
or a reshape message from deep inside NumPy, and a size argument never asks for unbounded work
(each has a documented upper bound).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import os
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["MAX_THREADS", "field_types", "integer", "real", "real_array", "threads"]

#: Upper bound of every C++ thread-count argument (``threads``; 0 means all cores).
MAX_THREADS = 1024


def real(
    name: str,
    value: Any,
    *,
    lo: float | None = None,
    hi: float | None = None,
    lo_open: bool = False,
) -> float:
    """A finite real number in [lo, hi] (or (lo, hi] with ``lo_open``).

    Parameters
    ----------
    name : str
        The argument's name in the error message.
    value : object
        The value to check: a Python or NumPy real number (not a bool, a string or complex).
    lo, hi : float, optional
        Bounds; None: unbounded on that side.
    lo_open : bool, optional
        Exclude ``lo`` itself.

    Returns
    -------
    float

    Raises
    ------
    TypeError
        If ``value`` is not a real number.
    ValueError
        If it is not finite or outside the bounds.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    try:
        v = float(value)
    except OverflowError:  # an int beyond the float range
        raise ValueError(f"{name} = {value!r} is beyond the float range") from None
    if not math.isfinite(v):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if lo is not None and (v < lo or (lo_open and v == lo)):
        op = ">" if lo_open else ">="
        raise ValueError(f"{name} must be {op} {lo:g}, got {value!r}")
    if hi is not None and v > hi:
        raise ValueError(f"{name} must be <= {hi:g}, got {value!r}")
    return v


#: What a field of each simple annotation must hold, and how an error says it.
_FIELD_KINDS = {"float": "a real number", "int": "an integer", "bool": "a bool"}


def _holds(kind: str, v: Any) -> bool:
    flag = isinstance(v, (bool, np.bool_))
    if kind == "bool":
        return flag
    if kind == "int":  # a float of integral value too, as a sweep's grid gives (8.0)
        integral_float = isinstance(v, float) and v.is_integer()
        return not flag and (isinstance(v, numbers.Integral) or integral_float)
    return not flag and isinstance(v, numbers.Real)


def field_types(obj: Any) -> None:
    """Check the fields of the dataclass instance ``obj`` whose annotation is ``float``,
    ``int`` or ``bool`` (or one of them ``| None``): a real number, an integer (or a float of
    integral value), a bool (a bool is neither number). Their values and the other fields are
    the class's own to check.

    Raises
    ------
    TypeError
        Naming ``Class.field`` and the value.
    """
    for f in dataclasses.fields(obj):
        ann = str(f.type if isinstance(f.type, str) else getattr(f.type, "__name__", ""))
        parts = [a.strip() for a in ann.split("|")]
        optional = "None" in parts
        kinds = [a for a in parts if a != "None"]
        if len(kinds) != 1 or kinds[0] not in _FIELD_KINDS:
            continue
        v = getattr(obj, f.name)
        if (v is None and optional) or _holds(kinds[0], v):
            continue
        what = _FIELD_KINDS[kinds[0]] + (" or None" if optional else "")
        raise TypeError(
            f"{type(obj).__name__}.{f.name} must be {what}, got {v!r} ({type(v).__name__})"
        )


def integer(name: str, value: Any, *, lo: int, hi: int) -> int:
    """An integer in [lo, hi] (a Python or NumPy integer; not a bool, a float or a string).

    Parameters
    ----------
    name : str
        The argument's name in the error message.
    value : object
        The value to check.
    lo, hi : int
        Inclusive bounds (the upper one is the documented bound on the work it asks for).

    Returns
    -------
    int

    Raises
    ------
    TypeError
        If ``value`` is not an integer.
    ValueError
        If it is outside [lo, hi].
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {value!r} ({type(value).__name__})")
    v = int(value)
    if not lo <= v <= hi:
        raise ValueError(f"{name} must be an integer in [{lo}, {hi}], got {v}")
    return v


def threads(value: Any, name: str = "threads") -> int:
    """A thread count in [0, :data:`MAX_THREADS`] (0: all cores), checked like :func:`integer`,
    as the count to start: at most this process's cores.

    The C++ solvers start one thread per share of work (a start state, a sample, a perturbed
    backward pass) on every call that shares it out, and their results do not depend on the
    count; on CPU-bound work a thread beyond the cores only adds its start and its switches
    (the open-loop plan of 1024 samples ran 23 times slower on 1024 threads than on 2, on two
    cores). So a count above the cores is taken as the cores.

    Parameters
    ----------
    value : object
        The value to check.
    name : str, optional
        The argument's name in the error message.

    Returns
    -------
    int
        0, or the count capped at the cores this process may run on.

    Raises
    ------
    TypeError
        If ``value`` is not an integer.
    ValueError
        If it is outside [0, MAX_THREADS].
    """
    n = integer(name, value, lo=0, hi=MAX_THREADS)
    return n if n == 0 else min(n, _cores())


def _cores() -> int:
    """The cores this process may run on (its CPU affinity where the platform reports it)."""
    affinity = getattr(os, "sched_getaffinity", None)
    return len(affinity(0)) if affinity is not None else os.cpu_count() or 1


def real_array(
    name: str, value: ArrayLike, *, finite: bool = True, ndim: tuple[int, ...] | None = None
) -> NDArray[np.float64]:
    """An array of real numbers as float64 (bool and integer arrays are converted).

    Parameters
    ----------
    name : str
        The argument's name in the error message.
    value : array_like
        The values.
    finite : bool, optional
        Reject NaN and inf.
    ndim : tuple of int, optional
        The admissible numbers of dimensions; default: any.

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    TypeError
        If ``value`` holds complex numbers, strings or other objects.
    ValueError
        If it is ragged, has another number of dimensions than ``ndim``, or (with ``finite``)
        a non-finite value; the message names ``name``.
    """
    if value is None:
        raise TypeError(f"{name} must be an array of real numbers, got None")
    try:
        a = np.asarray(value)
    except ValueError as e:  # ragged nested sequences
        raise ValueError(f"{name} must be a regular array of real numbers ({e})") from None
    if a.dtype.kind not in "fiub":
        raise TypeError(
            f"{name} must hold real numbers, got dtype {a.dtype} "
            f"({'complex values' if a.dtype.kind == 'c' else 'not numbers'})"
        )
    a = a.astype(np.float64, copy=False)
    if ndim is not None and a.ndim not in ndim:
        want = " or ".join(f"{d}-d" for d in ndim)
        raise ValueError(f"{name} must be {want}, got shape {a.shape}")
    if finite and not np.all(np.isfinite(a)):
        i = tuple(int(j) for j in np.argwhere(~np.isfinite(a))[0])
        raise ValueError(f"{name} contains a non-finite value {a[i]!r} at index {list(i)}")
    return a
