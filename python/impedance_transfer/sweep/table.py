"""The results table of a sweep: one row per configuration, written as JSON, CSV and Parquet.

A row holds ``hash``, ``status``, ``error``, ``seconds``, ``attempts``, ``worker``, every
configuration value as ``config.KEY`` and every result value as ``result.KEY`` (nested tables
flattened with dots; lists kept as lists in JSON and Parquet, as JSON text in CSV).
"""

from __future__ import annotations

import csv
import json
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .store import write_json_atomic

__all__ = ["flatten", "rows", "write_tables"]

log = logging.getLogger(__name__)

_META = ("hash", "status", "error", "seconds", "attempts", "worker")


def flatten(doc: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested tables as one level with dotted keys.

    Parameters
    ----------
    doc : mapping
        The nested document.
    prefix : str, optional
        Prepended to every key.

    Returns
    -------
    dict
    """
    out: dict[str, Any] = {}
    for k, v in doc.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping) and v:
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out


def rows(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The table's rows of a list of records (in that order).

    Parameters
    ----------
    records : list of dict
        Stored records (:func:`.registry.execute`).

    Returns
    -------
    list of dict
    """
    out = []
    for r in records:
        row = {k: r.get(k) for k in _META}
        row.update(flatten(r.get("config") or {}, "config."))
        row.update(flatten(r.get("result") or {}, "result."))
        out.append(row)
    return out


def _columns(table: list[dict[str, Any]]) -> list[str]:
    seen: dict[str, None] = dict.fromkeys(_META)
    for row in table:
        for k in row:
            seen.setdefault(k, None)
    return list(seen)


def write_tables(
    records: list[dict[str, Any]], out: Path, stem: str = "results"
) -> dict[str, Path]:
    """Write OUT/STEM.json (the records), OUT/STEM.csv (the rows) and, where pyarrow is
    installed, OUT/STEM.parquet.

    Parameters
    ----------
    records : list of dict
        The records, in configuration order.
    out : Path
        The folder.
    stem : str, optional
        The files' name.

    Returns
    -------
    dict
        "json", "csv" (and "parquet") -> the paths written.

    Raises
    ------
    OSError
        If a file cannot be written.
    """
    out = Path(out)
    paths = {"json": out / f"{stem}.json", "csv": out / f"{stem}.csv"}
    write_json_atomic(paths["json"], records)
    table = rows(records)
    cols = _columns(table)
    with open(paths["csv"], "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for row in table:
            w.writerow(
                {
                    k: json.dumps(v) if isinstance(v, (list, dict)) else ("" if v is None else v)
                    for k, v in ((c, row.get(c)) for c in cols)
                }
            )
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        log.debug("pyarrow not installed: no %s.parquet", stem)
        return paths
    columns: dict[str, list[Any]] = {c: [row.get(c) for row in table] for c in cols}
    arrays = {}
    for c, vals in columns.items():
        try:
            arrays[c] = pa.array(vals)
        except (pa.ArrowInvalid, pa.ArrowTypeError):  # mixed types: keep them as JSON text
            arrays[c] = pa.array([None if v is None else json.dumps(v) for v in vals])
    paths["parquet"] = out / f"{stem}.parquet"
    pq.write_table(pa.table(arrays), paths["parquet"])
    return paths
