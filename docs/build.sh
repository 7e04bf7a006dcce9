#!/usr/bin/env bash
# Build the documentation site into docs/_build/html; any warning fails the build.
#
#   bash docs/build.sh            # after `pip install ".[docs]"` (or an in-place developer build)
#
# The API reference imports the package, so impedance_transfer._core must be importable:
# from the installed wheel, or from python/ after a developer build (conf.py puts python/ first
# on sys.path). Extra arguments go to sphinx-build (e.g. -j auto, or -b linkcheck).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
exec python -m sphinx -W --keep-going -b html "$@" "$here" "$here/_build/html"
