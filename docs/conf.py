"""Sphinx configuration of the impedance-transfer documentation.

Build with ``bash docs/build.sh`` (or ``sphinx-build -W -b html docs docs/_build/html``). The
API reference imports the package, so the compiled extension ``_core`` must be importable: from
an installed wheel, or from ``python/`` after an in-place developer build.
"""

from __future__ import annotations

import sys
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))
# The source tree first only where a developer build put the extension there; else the
# installed package.
if any(
    p.suffix in (".so", ".pyd") for p in (ROOT / "python" / "impedance_transfer").glob("_core*")
):
    sys.path.insert(0, str(ROOT / "python"))

import impedance_transfer  # noqa: E402  (after the sys.path set-up above)

project = "impedance-transfer"
author = "The impedance-transfer developers"
copyright = "The impedance-transfer developers"
try:
    release = metadata.version("impedance-transfer")
except metadata.PackageNotFoundError:  # not installed: the package's own version
    release = impedance_transfer.__version__
version = release

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.mathjax",
    "numpydoc",
    "plant_registry",
    "docstring_compat",
    "repo_links",
]

# Links from the Markdown pages to files outside docs/ point into the repository browser.
repository_url = "https://github.com/impedance-transfer/impedance-transfer"
repository_branch = "main"

source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
root_doc = "index"
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store"]

# MyST: $...$ and $$...$$ math (as GitHub renders it), anchors for in-page links.
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence"]
myst_heading_anchors = 3

# autodoc: members in source order; the C++ extension is imported, never mocked.
autodoc_member_order = "bysource"
autodoc_typehints = "none"
autodoc_default_options = {"members": True, "undoc-members": False, "no-value": True}
# pylsl (the optional extra [lsl]) is needed only when a stream is opened: mocked, so that the
# docs build without liblsl.
autodoc_mock_imports = ["pylsl"]

# numpydoc renders the Parameters / Returns / Raises sections (validation off).
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_validation_checks: set[str] = set()
numpydoc_xref_param_type = False

html_theme = "furo"
html_title = f"impedance-transfer {release}"
