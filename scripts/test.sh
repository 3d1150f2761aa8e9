#!/usr/bin/env bash
# The test suite: unit tests and real solver runs on coarse meshes.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
exec .venv/bin/python -m pytest -q tests "$@"
