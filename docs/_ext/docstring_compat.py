"""Sphinx extension: the docstrings of the compiled extension ``impedance_transfer._core``.

They are written in the C++ bindings, where ``|`` (a norm) is plain text; here it is escaped so
that reST does not read a substitution. The hook runs before numpydoc's, so the escaped
docstrings go on to numpydoc.
"""

from __future__ import annotations

import importlib
from typing import Any

CORE_MODULE = "impedance_transfer._core"


def _owner_module(what: str, name: str, obj: Any) -> str | None:
    """The module that defines the documented object (its class's, for attributes)."""
    if what == "module":
        return name
    mod = getattr(obj, "__module__", None)
    if (isinstance(obj, type) or callable(obj)) and mod not in (None, "builtins"):
        return mod
    # attributes, properties and bound methods: the module of the object that holds them
    parts = name.split(".")
    for i in range(len(parts) - 1, 0, -1):
        try:
            holder: Any = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for attr in parts[i:-1]:
                holder = getattr(holder, attr)
        except AttributeError:
            return None
        if isinstance(holder, type):
            return holder.__module__
        return getattr(holder, "__name__", None)
    return None


def escape_core_docstring(
    app: Any, what: str, name: str, obj: Any, options: Any, lines: list[str]
) -> None:
    """Escape ``|`` in the docstrings of ``impedance_transfer._core``."""
    if lines and _owner_module(what, name, obj) == CORE_MODULE:
        lines[:] = [line.replace("|", "\\|") for line in lines]


def setup(app: Any) -> dict[str, Any]:
    app.connect("autodoc-process-docstring", escape_core_docstring, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
