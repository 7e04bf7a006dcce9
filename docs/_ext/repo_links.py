"""Sphinx extension: relative links from docs/ to files elsewhere in the repository.

The Markdown pages link to the repository's files by relative path (``../bench/README.md``,
``../cpp/include/impedance_transfer/plant.hpp``), which works when the pages are read in the
repository. The Sphinx site holds only docs/, so before parsing, each such link is rewritten to
the file's address in the repository browser (``repository_url`` in conf.py).
"""

from __future__ import annotations

import posixpath
import re
from pathlib import Path
from typing import Any

# [text](target) with a relative target (no scheme, not an anchor)
LINK = re.compile(r"(\]\()(?![a-z][a-z0-9+.-]*:|#)([^)\s]+)(\))")


def rewrite(app: Any, docname: str, source: list[str]) -> None:
    if Path(app.env.doc2path(docname)).suffix != ".md":
        return
    docs = Path(app.srcdir)
    root = docs.parent
    base = posixpath.dirname(docname)
    url = app.config.repository_url.rstrip("/")

    def repl(m: re.Match[str]) -> str:
        target = m.group(2)
        path, _, anchor = target.partition("#")
        resolved = (docs / base / path).resolve()
        try:
            resolved.relative_to(docs)
            return m.group(0)  # inside docs/: a document of the site
        except ValueError:
            pass
        try:
            rel = resolved.relative_to(root).as_posix()
        except ValueError:
            return m.group(0)
        kind = "tree" if resolved.is_dir() else "blob"
        link = f"{url}/{kind}/{app.config.repository_branch}/{rel}" + (
            f"#{anchor}" if anchor else ""
        )
        return f"{m.group(1)}{link}{m.group(3)}"

    source[0] = LINK.sub(repl, source[0])


def setup(app: Any) -> dict[str, Any]:
    app.add_config_value("repository_url", "", "env")
    app.add_config_value("repository_branch", "main", "env")
    app.connect("source-read", rewrite)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
