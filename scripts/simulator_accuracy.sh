#!/usr/bin/env bash
# Measures the accuracy experiment on the simulator's default drive, as hard as a real drive
# (traffic, per-laser gains, an INS's odometry error, auto-exposure; docs/simulator.md), and on
# the same drive with ideal sensors (--ideal), then rewrites docs/results.md with it
# (scripts/write_results.py, beside what scripts/real_roads.sh measured).
#
#   scripts/simulator_accuracy.sh [OUT]   OUT defaults to out/simulator; PARTS="default ideal"
#                                         (the default) names the parts to run, each 20
#                                         calibrations of about 2 min; parts run earlier into OUT
#                                         stay in the results
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/simulator}
real=${REAL_OUT:-$root/out/real_roads}
bin=${ROADCALIB:-$root/build/roadcalib}  # ROADCALIB: another build of it
[ -x "$bin" ] || "$root/scripts/build.sh"
mkdir -p "$out"

parts=${PARTS:-default ideal}
if [[ " $parts " == *" default "* ]]; then
  echo "== accuracy on the default drive" >&2
  "$bin" experiment accuracy --size full --out "$out/accuracy_default" > "$out/accuracy_default.txt"
fi
if [[ " $parts " == *" ideal "* ]]; then
  echo "== accuracy on the default drive with ideal sensors" >&2
  "$bin" simulate --scene "$root/assets/scenes/straight_crosswalk.yaml" --ideal \
      --out "$out/ideal_drive" --overwrite > /dev/null
  "$bin" experiment accuracy --size full --drive "$out/ideal_drive" --out "$out/accuracy_ideal" \
      > "$out/accuracy_ideal.txt"
fi
partial=$root/docs/results.md.partial
trap 'rm -f "$partial"' EXIT
python3 "$root/scripts/write_results.py" "$real" "$out" > "$partial"
mv "$partial" "$root/docs/results.md"
echo "wrote $root/docs/results.md" >&2
