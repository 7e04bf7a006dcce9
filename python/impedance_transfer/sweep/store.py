"""The resumable result store of a sweep: one JSON file per finished configuration.

Layout of the output folder::

    DIR/records/<hash>.json   one per finished configuration (ok or failed), written once
    DIR/sweep.json            the specification and the hashes of its configurations
    DIR/results.json, .csv    the results table (``table``), .parquet where pyarrow is installed
    DIR/.lock                 held (flock) while a sweep writes to DIR

Only the driver process writes records, each atomically (a temporary file renamed over the
final name), so a record is either complete or absent: a sweep killed at any point and started
again finds exactly the configurations that finished, and a configuration whose worker died and
was retried is stored once. The lock makes a second sweep on the same folder fail at once
instead of interleaving with the first.
"""

from __future__ import annotations

import fcntl
import json
import logging
import os
import tempfile
from pathlib import Path
from types import TracebackType
from typing import IO, Any

__all__ = ["ResultStore", "StoreLockedError"]

log = logging.getLogger(__name__)


class StoreLockedError(RuntimeError):
    """Another sweep is writing to the same output folder."""


def write_json_atomic(path: Path, doc: Any) -> None:
    """Write ``doc`` as JSON to ``path`` through a temporary file and a rename.

    Parameters
    ----------
    path : Path
        The destination.
    doc : object
        A JSON-ready document.

    Raises
    ------
    OSError
        If the folder is not writable.
    """
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(doc, f, indent=1, sort_keys=True, allow_nan=False)
            f.write("\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class ResultStore:
    """Records of finished configurations under ``root/records``, keyed by content hash.

    Parameters
    ----------
    root : str or Path
        The output folder (created).

    Raises
    ------
    OSError
        If the folder cannot be created.
    """

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self.records_dir = self.root / "records"
        self.records_dir.mkdir(parents=True, exist_ok=True)
        self._lock: IO[str] | None = None

    # -- locking --------------------------------------------------------------------------

    def lock(self) -> ResultStore:
        """Take the folder's lock (released by :meth:`unlock` or when the process dies).

        Returns
        -------
        ResultStore
            self.

        Raises
        ------
        StoreLockedError
            If another process holds it.
        """
        f = open(self.root / ".lock", "w")  # noqa: SIM115 - held open while locked
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.close()
            raise StoreLockedError(
                f"another sweep is writing to {self.root} (its .lock is held)"
            ) from None
        f.write(f"{os.getpid()}\n")
        f.flush()
        self._lock = f
        return self

    def unlock(self) -> None:
        """Release the lock (no-op if not held)."""
        if self._lock is not None:
            fcntl.flock(self._lock, fcntl.LOCK_UN)
            self._lock.close()
            self._lock = None

    def __enter__(self) -> ResultStore:
        return self.lock()

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.unlock()

    # -- records --------------------------------------------------------------------------

    def path(self, key: str) -> Path:
        """The record file of a hash."""
        return self.records_dir / f"{key}.json"

    def load(self, key: str) -> dict[str, Any] | None:
        """The stored record of ``key``, or None if absent or unreadable (logged).

        Parameters
        ----------
        key : str
            The configuration hash.

        Returns
        -------
        dict or None
        """
        p = self.path(key)
        try:
            rec = json.loads(p.read_text())
        except FileNotFoundError:
            return None
        except (OSError, ValueError) as e:
            log.warning("ignoring unreadable record %s (%s); it will be run again", p, e)
            return None
        if not isinstance(rec, dict) or rec.get("hash") != key:
            log.warning("ignoring record %s whose hash does not match its name", p)
            return None
        return rec

    def load_many(self, keys: list[str]) -> dict[str, dict[str, Any]]:
        """The stored records among ``keys``."""
        out = {}
        for k in keys:
            r = self.load(k)
            if r is not None:
                out[k] = r
        return out

    def save(self, record: dict[str, Any]) -> Path:
        """Store one record (atomically; replaces a record of the same hash).

        Parameters
        ----------
        record : dict
            A record with a ``hash``.

        Returns
        -------
        Path
            Its file.

        Raises
        ------
        OSError
            If it cannot be written.
        """
        p = self.path(record["hash"])
        write_json_atomic(p, record)
        return p

    def write_manifest(self, doc: dict[str, Any]) -> Path:
        """Write DIR/sweep.json (the specification and its hashes)."""
        p = self.root / "sweep.json"
        write_json_atomic(p, doc)
        return p
