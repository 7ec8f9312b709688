#!/usr/bin/env bash
# Installs what is missing, then configures and builds roadcalib into build/ (Release).
# Usage: scripts/build.sh   (environment: BUILD_DIR, default build; JOBS, default nproc)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}

"$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"
