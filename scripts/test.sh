#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test with ctest.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}

"$root/scripts/build.sh"
ctest --test-dir "$build_dir" --output-on-failure -j "${JOBS:-$(nproc)}"
# The parsers fuzzed and a unit subset under AddressSanitizer and UndefinedBehaviorSanitizer, in
# a clang build of its own (about 15 minutes from scratch on 2 cores); ROADCALIB_NO_SANITIZE=1
# leaves it out of a quick local run.
[ "${ROADCALIB_NO_SANITIZE:-0}" = 1 ] || "$root/scripts/sanitize.sh"
