"""A compiler launcher that reuses object files across rebuilds of the extension.

    python tools/objcache.py CACHE_DIR COMPILER ARGS...     (CMAKE_CXX_COMPILER_LAUNCHER)

pip builds every wheel in a fresh isolated environment, and scikit-build-core then clears the
CMake files of the persistent build folder, objects included; so a second ``pip install`` (for
example ``pip install ".[test]"`` after ``pip install .``) would compile everything again. This
launcher keys each compilation by the compiler's identity, its arguments (output paths left
out) and the preprocessed translation unit (every header's content), and keeps the object
under that key in CACHE_DIR, inside the build folder, which survives. A hit copies the object
(and the dependency file the preprocessor writes); a miss compiles as usual and stores the
result. Commands that do not compile one source (``-c``) run unchanged.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

MAX_ENTRIES = 200  # objects kept; the oldest are removed beyond this
# Options whose value is an output path: left out of the key.
PATH_OPTIONS = {"-o", "-MF", "-MT", "-MQ"}


def compiler_identity(compiler: str, cache: Path) -> str:
    """`compiler --version` plus the executable's size and mtime, cached per executable."""
    exe = shutil.which(compiler) or compiler
    st = os.stat(exe)
    tag = hashlib.sha256(f"{exe}:{st.st_size}:{st.st_mtime_ns}".encode()).hexdigest()[:16]
    record = cache / f"compiler-{tag}.txt"
    if not record.exists():
        out = subprocess.run([exe, "--version"], capture_output=True, text=True, check=False)
        tmp = record.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(f"{exe}\n{out.stdout}")
        os.replace(tmp, record)
    return record.read_text()


def split_args(args: list[str]) -> tuple[list[str], str | None]:
    """(arguments without output paths, the object path)."""
    key_args: list[str] = []
    output = None
    skip = False
    for i, a in enumerate(args):
        if skip:
            skip = False
            continue
        if a in PATH_OPTIONS:
            if a == "-o":
                output = args[i + 1]
            skip = True
            continue
        key_args.append(a)
    return key_args, output


def preprocess_command(compiler: str, args: list[str]) -> list[str]:
    """The compile command turned into preprocessing to stdout (the -MD/-MF dependency file is
    still written, as the build tool expects)."""
    out: list[str] = []
    skip = False
    for _i, a in enumerate(args):
        if skip:
            skip = False
            continue
        if a == "-o":
            skip = True
            continue
        if a == "-c":
            continue
        out.append(a)
    return [compiler, *out, "-E", "-o", "-"]


def prune(cache: Path) -> None:
    objects = sorted(cache.glob("*.o"), key=lambda p: p.stat().st_mtime)
    for old in objects[:-MAX_ENTRIES]:
        old.unlink(missing_ok=True)


def main(argv: list[str]) -> int:
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    cache, compiler, args = Path(argv[1]), argv[2], argv[3:]
    if "-c" not in args or "-o" not in args:
        return subprocess.call([compiler, *args])
    cache.mkdir(parents=True, exist_ok=True)
    key_args, output = split_args(args)
    pre = subprocess.run(preprocess_command(compiler, args), capture_output=True, check=False)
    if pre.returncode != 0 or output is None:  # let the real compile report the error
        return subprocess.call([compiler, *args])
    h = hashlib.sha256()
    h.update(compiler_identity(compiler, cache).encode())
    h.update("\0".join(key_args).encode())
    h.update(pre.stdout)
    entry = cache / f"{h.hexdigest()}.o"
    if entry.exists():
        shutil.copyfile(entry, output)
        os.utime(entry)  # recently used: pruned last
        return 0
    rc = subprocess.call([compiler, *args])
    if rc == 0:
        fd, tmp = tempfile.mkstemp(dir=cache, suffix=".tmp")
        os.close(fd)
        shutil.copyfile(output, tmp)
        os.replace(tmp, entry)
        prune(cache)
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv))
