"""Sphinx extension: docstrings that are not (yet) reStructuredText.

Two kinds of docstrings are shown as written instead of being parsed as reST:

- the docstrings of the modules in ``PLAIN_TEXT_MODULES``, which are written as free text
  (``name: meaning`` lists, ``|x|`` for norms) rather than numpydoc sections: each is shown as a
  preformatted block. Remove a module from the set once its docstrings are numpydoc.
- the docstrings of the compiled extension ``impedance_transfer._core`` (written in the C++
  bindings), where ``|`` (a norm) is escaped so that reST does not read a substitution.

The hook runs before numpydoc's. A verbatim docstring carries numpydoc's own "processed"
marker, so numpydoc leaves it as it is; the escaped ``_core`` docstrings go on to numpydoc.
"""

from __future__ import annotations

import importlib
from typing import Any

from numpydoc.numpydoc import DEDUPLICATION_TAG

#: Modules whose docstrings are free text, rendered verbatim.
PLAIN_TEXT_MODULES = {
    "impedance_transfer.studies.ranges",
    "impedance_transfer.studies.table1.study",
    "impedance_transfer.studies.table1.expert",
    "impedance_transfer.studies.table1.calibration",
    "impedance_transfer.studies.teleoperation.study",
    "impedance_transfer.studies.teleoperation.metrics",
    "impedance_transfer.studies.human_hitting.study",
    "impedance_transfer.studies.human_hitting.preprocessing",
    "impedance_transfer.studies.human_hitting.identification",
    "impedance_transfer.studies.human_hitting.subject",
}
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


def protect_docstring(app: Any, what: str, name: str, obj: Any, options: Any,
                      lines: list[str]) -> None:
    if not lines:
        return
    mod = _owner_module(what, name, obj)
    if mod in PLAIN_TEXT_MODULES:
        body = [("    " + line) if line.strip() else "" for line in lines]
        lines[:] = ["::", ""] + body + ["", "..", DEDUPLICATION_TAG]
    elif mod == CORE_MODULE:
        lines[:] = [line.replace("|", "\\|") for line in lines]


def setup(app: Any) -> dict[str, Any]:
    app.connect("autodoc-process-docstring", protect_docstring, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
