#!/usr/bin/env bash
# Measures roadcalib on the real KITTI drives beside the repository (../shared/data/kitti_raw)
# and writes docs/results.md from what it measured (scripts/write_results.py).
#
#   scripts/real_roads.sh [OUT]      OUT defaults to out/real_roads; SEEDS=N seeded starts on 0013
#                                    (default 5, the issue's measure is 20: about 2.5 min each;
#                                    the checked run from the truth about 15 min)
#
# Every figure in docs/results.md comes from the files this writes under OUT.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/real_roads}
seeds=${SEEDS:-5}
bin=${ROADCALIB:-$root/build/roadcalib}  # ROADCALIB: another build of it
kitti=$root/../shared/data/kitti_raw/2011_09_26
d13=$kitti/2011_09_26_drive_0013_sync
d09=$kitti/2011_09_26_drive_0009_sync
d02=$kitti/2011_09_26_drive_0002_sync
[ -x "$bin" ] || "$root/scripts/build.sh"
mkdir -p "$out"

# Drive 0002 is 8 m long: every image may be used, though little road is mapped after it.
printf 'map:\n  min_path_ahead_m: 0\n' > "$out/short_drive.yaml"

run() { echo "== $*" >&2; "$@" > /dev/null; }
# A calibration that does not converge exits 3; its calibration.json says why, and counts. The
# terminal's summary (with the report's verdict) is kept beside its folder as FOLDER.txt.
calibrate() {
  local dir=${*: -1}
  echo "== calibrate $*" >&2
  "$bin" calibrate "$@" 2> /dev/null | grep -v '^\[' > "$dir.txt" || [ "${PIPESTATUS[0]}" -eq 3 ]
}

# From KITTI's calibration with the self-checks (the default: three starts, the right camera,
# every other image against the rest) for the verdict a user would get; the other runs are single
# calibrations (--no-checks), comparable with one another and about 5 times faster.
# A longer time budget than the default 1800 s, so that every check runs on a machine busy with
# other work too (on 2 cores alone it takes about 20 minutes).
printf 'checks:\n  time_budget_s: 3600\n' > "$out/long_budget.yaml"
calibrate "$d13" --lidar-azimuth 90:270 --init-perturb 0,0 --config "$out/long_budget.yaml" \
    --out "$out/0013_from_truth_checked"
calibrate "$d13" --lidar-azimuth 90:270 --init-perturb 0,0 --no-checks --out "$out/0013_from_truth"
# The odometry as it comes, without the levelling on the road (map: {level_on_road: false}).
printf 'map:\n  level_on_road: false\n' > "$out/no_levelling.yaml"
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --config "$out/no_levelling.yaml" \
    --out "$out/0013_from_truth_unlevelled"
for s in $(seq 1 "$seeds"); do
  calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0.3,3 --seed "$s" --out "$out/0013_seed_$s"
done
printf 'map:\n  register_scans: true\n  register_scans_heading: false\n' > "$out/pitch_registration.yaml"
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-elevation-correction 0.205 \
    --out "$out/0013_from_truth_elevation"
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-elevation-correction 0.205 \
    --config "$out/pitch_registration.yaml" --out "$out/0013_from_truth_elevation_pitch_registration"
# The corrected variant from seeded starts too (up to three), and on 0002: whether it should be the
# default.
for s in $(seq 1 "$(( seeds < 3 ? seeds : 3 ))"); do
  calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0.3,3 --seed "$s" \
      --kitti-elevation-correction 0.205 --config "$out/pitch_registration.yaml" \
      --out "$out/0013_elevation_pitch_registration_seed_$s"
done
calibrate "$d09" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --out "$out/0009_from_truth"
calibrate "$d09" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-elevation-correction 0.205 \
    --config "$out/pitch_registration.yaml" --out "$out/0009_from_truth_elevation_pitch_registration"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_drive.yaml" --out "$out/0002_from_truth"
# The trajectory's positions as the devkit reads them (the GPS-blended latitude, longitude and
# altitude), and all three from the OXTS's velocity, against the default (east and north from the
# velocity, the height from the altitude).
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions gps \
    --out "$out/0013_from_truth_gps"
calibrate "$d09" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions gps \
    --out "$out/0009_from_truth_gps"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_drive.yaml" --kitti-oxts-positions gps \
    --out "$out/0002_from_truth_gps"
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions velocity \
    --out "$out/0013_from_truth_velocity"
calibrate "$d09" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions velocity \
    --out "$out/0009_from_truth_velocity"
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions velocity \
    --kitti-elevation-correction 0.205 --out "$out/0013_from_truth_velocity_elevation"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_drive.yaml" --kitti-oxts-positions velocity \
    --out "$out/0002_from_truth_velocity"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_drive.yaml" --kitti-elevation-correction 0.205 \
    --out "$out/0002_from_truth_elevation"
cat "$out/short_drive.yaml" "$out/pitch_registration.yaml" > "$out/short_drive_pitch_registration.yaml"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_drive_pitch_registration.yaml" \
    --kitti-elevation-correction 0.205 --out "$out/0002_from_truth_elevation_pitch_registration"
# The camera's direction of travel (its stereo motion) against the odometry's, and calibrations
# with it as a cost (costs: {use_travel: true}), with the positions from the OXTS's velocity.
printf 'costs: {use_travel: true}\n' > "$out/travel.yaml"
printf 'costs: {use_travel: true}\nmap:\n  min_path_ahead_m: 0\n' > "$out/short_travel.yaml"
for d in 0013 0009 0002; do
  for positions in velocity velocity-horizontal gps; do
    run "$bin" experiment travel --drive "$kitti/2011_09_26_drive_${d}_sync" --size full \
        --kitti-oxts-positions "$positions" --out "$out/${d}_travel_${positions}"
  done
done
for positions in velocity velocity-horizontal; do
  calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions "$positions" \
      --config "$out/travel.yaml" --out "$out/0013_from_truth_travel_${positions}"
done
calibrate "$d09" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --kitti-oxts-positions velocity \
    --config "$out/travel.yaml" --out "$out/0009_from_truth_travel_velocity"
calibrate "$d02" --no-checks --init-perturb 0,0 --kitti-oxts-positions velocity \
    --config "$out/short_travel.yaml" --out "$out/0002_from_truth_travel_velocity"
for s in $(seq 1 "$(( seeds < 3 ? seeds : 3 ))"); do
  calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0.3,3 --seed "$s" \
      --kitti-oxts-positions velocity --config "$out/travel.yaml" --out "$out/0013_travel_velocity_seed_$s"
done
# The camera's road mask with its surrounded holes filled, from KITTI's calibration and from the
# seeded starts, and so with the road's paint compared in place of the image's edges.
printf 'road_mask_fill_holes: 0.02\n' > "$out/filled.yaml"
printf 'road_mask_fill_holes: 0.02\nmap:\n  min_path_ahead_m: 0\n' > "$out/short_filled.yaml"
printf 'road_mask_fill_holes: 0.02\ncosts:\n  edges: paint\n' > "$out/paint.yaml"
printf 'road_mask_fill_holes: 0.02\ncosts:\n  edges: paint\nmap:\n  min_path_ahead_m: 0\n' > "$out/short_paint.yaml"
for d in 13 09; do
  calibrate "$kitti/2011_09_26_drive_00${d}_sync" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 \
      --config "$out/filled.yaml" --out "$out/00${d}_from_truth_filled"
done
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_filled.yaml" --out "$out/0002_from_truth_filled"
for s in $(seq 1 "$seeds"); do
  calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0.3,3 --seed "$s" \
      --config "$out/filled.yaml" --out "$out/0013_filled_seed_$s"
done
calibrate "$d13" --lidar-azimuth 90:270 --no-checks --init-perturb 0,0 --config "$out/paint.yaml" \
    --out "$out/0013_from_truth_paint"
calibrate "$d02" --no-checks --init-perturb 0,0 --config "$out/short_paint.yaml" --out "$out/0002_from_truth_paint"
run "$bin" experiment sensitivity --drive "$d13" --lidar-azimuth 90:270 --size full \
    --out "$out/0013_sensitivity"
run "$bin" experiment stereo --drive "$d13" --lidar-azimuth 90:270 --camera 0 --size full \
    --out "$out/0013_stereo"
run "$bin" experiment stereo-depth --drive "$d02" --size full --out "$out/0002_stereo_depth"
run "$bin" experiment stereo-depth --drive "$d09" --size full --out "$out/0009_stereo_depth"
run "$bin" experiment stereo-depth --drive "$d13" --size full --out "$out/0013_stereo_depth"
for d in 0002 0009; do
  run "$bin" experiment stereo-depth --drive "$kitti/2011_09_26_drive_${d}_sync" --size full \
      --kitti-elevation-correction 0.205 --out "$out/${d}_stereo_depth_elevation"
done
# The map against each image's own scan in front (0009 has the whole LiDAR; its map is built from
# the rear half), levelled as by default, without the levelling, and levelled with the scanner's
# elevations corrected.
run "$bin" experiment scan-on-map --drive "$d09" --lidar-azimuth 90:270 --size full \
    --out "$out/0009_scan_on_map"
run "$bin" experiment scan-on-map --drive "$d09" --lidar-azimuth 90:270 --size full \
    --config "$out/no_levelling.yaml" --out "$out/0009_scan_on_map_unlevelled"
run "$bin" experiment scan-on-map --drive "$d09" --lidar-azimuth 90:270 --size full \
    --kitti-elevation-correction 0.205 --out "$out/0009_scan_on_map_elevation"
partial=$root/docs/results.md.partial
trap 'rm -f "$partial"' EXIT
sim=${SIM_OUT:-$root/out/simulator}  # what scripts/simulator_accuracy.sh measured, if it ran
if [ -d "$sim" ]; then
  python3 "$root/scripts/write_results.py" "$out" "$sim" > "$partial"
else
  python3 "$root/scripts/write_results.py" "$out" > "$partial"
fi
mv "$partial" "$root/docs/results.md"
echo "wrote $root/docs/results.md" >&2
