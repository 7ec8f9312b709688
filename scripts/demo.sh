#!/usr/bin/env bash
# The README's first command: installs what is missing, builds, then runs the main job on the
# embedded default: simulates the straight urban road with a crosswalk (assets/scenes), calibrates
# the camera against its two side LiDARs from the simulator's seeded initial guess, and prints
# where the report is. Output goes to out/demo (replaced on every run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
out=${DEMO_OUT:-$root/out/demo}

"$root/scripts/build.sh"
mkdir -p "$out"
# --overwrite: a demo run again replaces the drive the last one simulated (only roadcalib's own
# files are replaced; docs/output-rule.md).
"$build_dir/roadcalib" simulate --scene "$root/assets/scenes/straight_crosswalk.yaml" \
  --out "$out/drive" --overwrite
status=0
"$build_dir/roadcalib" calibrate "$out/drive" --out "$out/calibration" || status=$?
echo
echo "demo: open $out/calibration/report.html (result: $out/calibration/calibration.json)"
# 3 means the calibration ran but did not converge: the report says why; not a broken demo.
[ "$status" -eq 0 ] || [ "$status" -eq 3 ]
