#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine (apt packages) and runs the tests, as CI does (.ci/run):
#   0. the C++ sources' format (.clang-format, tools/check_format.sh: a second or so);
#   1. the whole suite in the `default` build (RelWithDebInfo), benchmarks' smoke run included;
#      then castor as users install it, from that build tree (tools/test_packages.sh): the Debian
#      package and a pip install into a venv, each used from another folder;
#   2. the whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (`sanitize`);
#   3. each libFuzzer target (scene parser, URDF loader) for FUZZ_SECONDS (default 60).
# Usage: tools/run_tests.sh [--quick]     --quick: stage 1 only (a developer's edit-test loop)
# Exits non-zero at the first stage that fails.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
case "${1:-}" in
  "") ;;
  --quick) quick=1 ;;
  *) echo "usage: tools/run_tests.sh [--quick]" >&2; exit 2 ;;
esac
jobs="$(nproc)"
stage() { echo "== $* ($(date -u +%H:%M:%S))" >&2; }

tools/install_deps.sh --cfd   # OpenFOAM too: the tests run castor cfd on a coarse case

stage "format"
tools/check_format.sh

stage "default build and tests"
cmake --preset default >/dev/null
cmake --build --preset default -j "$jobs"
ctest --preset default -j "$jobs"
stage "packages: the Debian package and pip, installed and used from another folder"
tools/test_packages.sh build/default
[ "$quick" -eq 1 ] && exit 0

stage "sanitize build (ASan + UBSan) and tests"
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j "$jobs"
ctest --preset sanitize -j "$jobs"

stage "fuzzing, ${FUZZ_SECONDS:-60} s per target"
tools/run_fuzz.sh "${FUZZ_SECONDS:-60}"
stage "all tests passed"
