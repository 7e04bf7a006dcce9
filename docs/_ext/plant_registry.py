"""Sphinx extension: the plant classes of ``impedance_transfer.plants.REGISTRY``.

The plant classes are generated at import time from the C++ registry, so their reference is
generated too: the directive ``.. plant-registry::`` writes one section per registry entry with
the class signature, its commands and its parameters (name, unit, default and doc, all read from
``cls.info``), its presets and its closed forms. A plant added to the registry appears here
without an edit to the documentation. The generated classes are skipped by ``automodule`` so
that each is documented once.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from docutils import nodes
from docutils.statemachine import StringList
from sphinx.util.docutils import SphinxDirective
from sphinx.util.nodes import nested_parse_with_titles


def _value(v: Any) -> str:
    """A default value as it is typed in Python."""
    if isinstance(v, np.ndarray):
        return repr(v.tolist())
    return repr(v)


def _cell(text: str) -> str:
    """A table cell: reST-escaped text, or "(none)" (a bare "-" would start a list)."""
    return text.replace("|", "\\|") if text else "(none)"


def _preset_doc(cls: type, preset: str) -> str:
    """The preset's one-line doc (pybind11 puts the signature on the first line)."""
    doc = (getattr(cls, preset).__doc__ or "").strip().splitlines()
    doc = [line for line in doc if "->" not in line and line.strip()]
    return " ".join(doc).rstrip(".")


def plant_rst(cls: Any) -> list[str]:
    """The reST of one plant class."""
    info = cls.info
    args = ", ".join(f"{f.name}={_value(f.default)}" for f in info.params)
    role = "human (a demonstrator)" if info.role.name == "human" else "robot"
    closed = bool(cls.has_closed_form)
    title = f"{info.class_name}"
    lines = [
        title,
        "-" * len(title),
        "",
        f".. py:class:: {info.class_name}(*, params=None, {args})",
        "   :module: impedance_transfer.plants",
        "",
        f"   {info.summary}.",
        "",
        (
            f'   Registry name ``{info.name}`` (``REGISTRY["{info.name}"]``); {role}; '
            f"P = {info.P} joint{'s' if info.P > 1 else ''}, S = {info.S} commands; "
            f"features {', '.join(f'``{n}``' for n in info.feature_names)}; "
            f"servo-lag dynamics: {'yes' if info.has_servo else 'no'}; "
            f"closed-form equilibrium and stiffness: {'yes' if closed else 'no'}."
        ),
        "",
        "   .. list-table:: Commands ``u``",
        "      :header-rows: 1",
        "      :widths: 15 15 70",
        "",
        "      * - name",
        "        - unit",
        "        - meaning",
    ]
    for c in info.commands:
        lines += [
            f"      * - ``{c.name}``",
            f"        - {_cell(c.unit)}",
            f"        - {_cell(c.doc)}",
        ]
    lines += [
        "",
        "   .. list-table:: Keyword parameters",
        "      :header-rows: 1",
        "      :widths: 15 15 25 45",
        "",
        "      * - name",
        "        - unit",
        "        - default",
        "        - meaning",
    ]
    for f in info.params:
        lines += [
            f"      * - ``{f.name}``",
            f"        - {_cell(f.unit)}",
            f"        - ``{_value(f.default)}``",
            f"        - {_cell(f.doc)}",
        ]
    lines.append("")
    for preset in info.presets:
        lines += [
            f"   .. py:method:: {preset}(**overrides)",
            "      :classmethod:",
            "",
            (
                f"      Preset: {_preset_doc(cls, preset)}. The same as "
                f'``{info.class_name}.preset("{preset}", **overrides)``.'
            ),
            "",
        ]
    if closed:
        lines += [
            "   .. py:method:: closed_form_equilibrium(u)",
            "",
            (
                "      Equilibrium q0(u) in closed form (checked against the Newton solve); see "
                ":meth:`Plant.closed_form_equilibrium`."
            ),
            "",
            "   .. py:method:: closed_form_stiffness(u)",
            "",
            (
                "      Equilibrium stiffness K(u) in closed form; see "
                ":meth:`Plant.closed_form_stiffness`."
            ),
            "",
        ]
    lines += ["   All other methods are those of :class:`Plant`.", ""]
    return lines


class PlantRegistryDirective(SphinxDirective):
    """``.. plant-registry::``: one section per entry of ``plants.REGISTRY``."""

    has_content = False

    def run(self) -> list[nodes.Node]:
        from impedance_transfer.plants import REGISTRY

        lines: list[str] = [".. py:currentmodule:: impedance_transfer.plants", ""]
        for cls in REGISTRY.values():
            lines += plant_rst(cls)
        node = nodes.section()
        node.document = self.state.document
        nested_parse_with_titles(self.state, StringList(lines, source="plant-registry"), node)
        return node.children


def skip_registry_classes(
    app: Any, what: str, name: str, obj: Any, skip: bool, options: Any
) -> bool | None:
    """Skip the generated plant classes in automodule (the directive documents them)."""
    from impedance_transfer.plants import REGISTRY

    if isinstance(obj, type) and obj in REGISTRY.values():
        return True
    return None


def setup(app: Any) -> dict[str, Any]:
    app.add_directive("plant-registry", PlantRegistryDirective)
    app.connect("autodoc-skip-member", skip_registry_classes)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
