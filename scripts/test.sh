#!/usr/bin/env bash
# Sets up a fresh Debian machine, builds PolySeg and runs the whole test suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh"
ctest --test-dir "${POLYSEG_BUILD_DIR:-$root/build}" --output-on-failure -j "$(nproc)"
