#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, and runs the main job on the
# embedded default. Until the calibrator lands this is `roadcalib info` on KITTI drive 0002.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}

"$root/scripts/build.sh"
"$build_dir/roadcalib" info "$root/../shared/data/kitti_raw/2011_09_26/2011_09_26_drive_0002_sync"
