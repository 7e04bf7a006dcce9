"""The content hash of one configuration: the key under which its result is stored.

The hash is the SHA-256 of the canonical JSON of ``{"study": ..., "config": ...}`` (keys
sorted, no whitespace, floats by their shortest round-trip repr), so the same study and the
same values give the same key in every process and on every machine, and any change of a value
gives another key. Integers and floats are different values (``1`` and ``1.0`` hash apart),
as TOML and JSON keep them apart.
"""

from __future__ import annotations

import hashlib
import json
import math
from typing import Any

__all__ = ["canonical", "config_hash"]


def _check(value: Any, path: str) -> None:
    """Raise if ``value`` is not made of JSON types with finite floats."""
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str):
                raise TypeError(f"configuration key {path}{k!r} must be a string")
            _check(v, f"{path}{k}.")
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check(v, f"{path}{i}.")
    elif isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"configuration value {path.rstrip('.')} must be finite, got {value}")
    elif value is not None and not isinstance(value, (str, int, bool)):
        raise TypeError(
            f"configuration value {path.rstrip('.')} must be a JSON type (str, int, float, "
            f"bool, list, table), got {type(value).__name__}"
        )


def canonical(value: Any) -> str:
    """The canonical JSON text of a configuration.

    Parameters
    ----------
    value : object
        Strings, numbers, booleans, None, lists and string-keyed dicts.

    Returns
    -------
    str

    Raises
    ------
    TypeError
        If a value is not a JSON type or a key is not a string.
    ValueError
        If a float is NaN or infinite.
    """
    _check(value, "")
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False)


def config_hash(study: str, config: dict[str, Any]) -> str:
    """The store key of one configuration of ``study``.

    Parameters
    ----------
    study : str
        The study's name (or ``module:function``).
    config : dict
        The configuration (keyword arguments of the study function).

    Returns
    -------
    str
        64 hex digits.

    Raises
    ------
    TypeError, ValueError
        As for :func:`canonical`.
    """
    text = canonical({"study": study, "config": config})
    return hashlib.sha256(text.encode()).hexdigest()
