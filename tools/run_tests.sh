#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (apt packages), builds castor with the `default` preset and
# runs the whole test suite. Usage: tools/run_tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
ctest --preset default -j "$(nproc)"
