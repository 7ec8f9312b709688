#!/usr/bin/env python3
"""Writes docs/results.md (to stdout) from what scripts/real_roads.sh measured under OUT.

Every figure on the page is read from OUT: the calibrations' calibration.json and terminal
summaries, the sensitivity experiment's sensitivity.csv and the stereo-depth experiments' CSVs.
Nothing is typed by hand, so the page says what the last run measured and nothing else.
"""
import csv
import datetime
import glob
import json
import os
import re
import sys

AXES = ["x", "y", "z", "roll", "pitch", "yaw"]
UNITS = {"x": "m", "y": "m", "z": "m", "roll": "deg", "pitch": "deg", "yaw": "deg"}


def load_json(path):
    with open(path) as f:
        return json.load(f)


def verdict_of(calibration):
    """The verdict's level from a calibration.json (what the report shows at its top)."""
    return calibration.get("verdict", {}).get("level", "?")


def checks_section(out, name):
    """The verdict's checks and the self-checks' measurements of one calibration."""
    path = os.path.join(out, name, "calibration.json")
    if not os.path.exists(path):
        return []
    j = load_json(path)
    lines = ["| check | state | what it found |", "|---|---|---|"]
    for c in j.get("verdict", {}).get("checks", []):
        detail = c["detail"].replace("|", "/")
        lines.append(f"| {c['name']} | {c['state']} | {detail} |")
    error = j.get("error", {})
    lines.append("")
    lines.append(f"Verdict: **{verdict_of(j)}**; against KITTI's calibration (not part of the verdict) "
                 f"{error.get('translation_m', float('nan')):.3f} m and "
                 f"{error.get('rotation_deg', float('nan')):.2f} deg; the calibration with its checks took "
                 f"{j.get('timings_s', {}).get('total', 0.0):.0f} s; the trajectory's positions: "
                 f"{j.get('drive', {}).get('loader', {}).get('kitti_oxts_positions', 'gps')}.")
    return lines


def calibration_row(out, name):
    folder = os.path.join(out, name)
    path = os.path.join(folder, "calibration.json")
    if not os.path.exists(path):
        return None
    j = load_json(path)
    error = j.get("error")
    if error is None:
        return None
    axes = error["per_axis"]
    seconds = j.get("timings_s", {}).get("total", 0.0)
    return {
        "name": name,
        "status": j.get("status", "?"),
        "verdict": verdict_of(j),
        "initial_m": error["initial_translation_m"],
        "initial_deg": error["initial_rotation_deg"],
        "m": error["translation_m"],
        "deg": error["rotation_deg"],
        "axes": [axes[a + ("_m" if UNITS[a] == "m" else "_deg")] for a in AXES],
        "seconds": seconds,
        # calibration.json files written before the option existed were made with the GPS's
        "positions": j.get("drive", {}).get("loader", {}).get("kitti_oxts_positions", "gps"),
        "registration": j.get("map", {}).get("scan_registration"),
        # a configuration written before the option existed ran without it
        "road_mask": "filled" if j.get("configuration", {}).get("road_mask_fill_holes", 0) > 0
                     else "as matched",
        "edges": j.get("configuration", {}).get("costs", {}).get("edges", "gradient"),
        "levelling": j.get("map", {}).get("road_levelling"),
    }


def calibration_table(rows):
    lines = ["| run | positions | road mask | status | verdict | start (m, deg) | error (m, deg) | x | y | z (m) | roll | pitch | yaw (deg) | time (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        a = r["axes"]
        lines.append(
            f"| {r['name']} | {r['positions']} | {r['road_mask']} | {r['status']} | {r['verdict']} | {r['initial_m']:.3f}, {r['initial_deg']:.2f} "
            f"| {r['m']:.3f}, {r['deg']:.2f} | {a[0]:+.3f} | {a[1]:+.3f} | {a[2]:+.3f} "
            f"| {a[3]:+.2f} | {a[4]:+.2f} | {a[5]:+.2f} | {r['seconds']:.0f} |")
    return "\n".join(lines)


def positions_section(out):
    """Each drive from KITTI's calibration with the OXTS's GPS positions against the default."""
    pairs = [(calibration_row(out, f"{d}_from_truth_gps"), calibration_row(out, f"{d}_from_truth"),
              calibration_row(out, f"{d}_from_truth_velocity")) for d in ("0013", "0009", "0002")]
    pairs = [pair for pair in pairs if pair[0] and pair[1]]
    if not pairs:
        return
    p = print
    p("### Where the trajectory's positions come from")
    p()
    p("KITTI raw drives with the trajectory's east and north from the OXTS's velocity "
      "integrated with its heading and its height from the altitude (`--kitti-oxts-positions "
      "velocity-horizontal`, the default), and with the GPS-blended latitude, longitude and altitude "
      "(`gps`, the devkit's way), and all three from the velocity (`velocity`; on 0013 also with "
      "the scanner's elevations raised by 0.205 deg, `_elevation`). The levelling's spread is the road's height difference between "
      "scans nine sweeps apart, before and after the levelling (median over their cells): a "
      "measure of the map's own consistency that needs no ground truth.")
    p()
    rows = [r for pair in pairs for r in pair if r]
    corrected = calibration_row(out, "0013_from_truth_velocity_elevation")
    if corrected:
        rows.append(corrected)
    p(calibration_table(rows))
    p()
    p("| run | positions | levelling's spread before -> after (m) | levelling applied |")
    p("|---|---|---|---|")
    for r in rows:
        lev = r["levelling"] or {}
        if "spread_before_m" in lev:
            p(f"| {r['name']} | {r['positions']} | {lev['spread_before_m']:.4f} -> "
              f"{lev['spread_after_m']:.4f} | {lev.get('applied', False)} |")
    p()


def road_mask_section(out):
    """Each drive from KITTI's calibration with the camera's road mask as stereo matched it (the
    default), with its surrounded holes filled, and so with the paint compared instead of edges;
    drive 0013 from the seeded starts with the mask filled."""
    rows = [calibration_row(out, f"{d}_from_truth{v}") for d in ("0013", "0009", "0002")
            for v in ("", "_filled", "_paint")]
    rows = [r for r in rows if r]
    if not any(r["name"].endswith("_filled") for r in rows):
        return
    p = print
    p("### The camera's road mask and the image terms")
    p()
    p("From KITTI's calibration with the camera's road mask as stereo matched it (the default), "
      "with the holes the road surrounds filled (`road_mask_fill_holes: 0.02`, `_filled`), and so "
      "with the road's paint compared in place of edges (`costs: {edges: paint}`, `_paint`; the "
      "edges column).")
    p()

    def with_edges(table_rows):
        lines = calibration_table(table_rows).split("\n")
        lines[0] += " edges |"
        lines[1] += "---|"
        for k, r in enumerate(table_rows):
            lines[k + 2] += f" {r['edges']} |"
        return "\n".join(lines)

    p(with_edges(rows))
    p()
    seed_rows = seeded_rows(out, "0013_filled_seed_")
    if seed_rows:
        m = [r["m"] for r in seed_rows]
        d = [r["deg"] for r in seed_rows]
        p(f"Drive 0013 from {len(seed_rows)} seeded starts with the mask filled: median "
          f"{median(m):.3f} m and {median(d):.2f} deg, worst {max(m):.3f} m and {max(d):.2f} deg.")
        p()
        p(with_edges(seed_rows))
        p()


def scan_on_map(folder):
    """experiment scan-on-map's road table (per image and depth band) and its optima."""
    road = os.path.join(folder, "scan_on_map_road.csv")
    optimum = os.path.join(folder, "scan_on_map.csv")
    if not (os.path.exists(road) and os.path.exists(optimum)):
        return None
    bands, frames = {}, set()
    with open(road) as f:
        for row in csv.DictReader(f):
            key = (float(row["depth_low_m"]), float(row["depth_high_m"]))
            bands.setdefault(key, {})[row["frame"]] = float(row["median_map_minus_scan_m"])
            frames.add(row["frame"])
    with open(optimum) as f:
        optima = {row["points"]: row for row in csv.DictReader(f)}
    return {"bands": bands, "frames": sorted(frames, key=int), "optima": optima}


def levelling_section(out, rows):
    p = print
    pairs = [(r, l) for r, l in ((r, r["levelling"]) for r in rows) if l]
    variants = [(name, scan_on_map(os.path.join(out, name))) for name in
                ["0009_scan_on_map_unlevelled", "0009_scan_on_map", "0009_scan_on_map_elevation"]]
    variants = [(n, v) for n, v in variants if v]
    if not pairs and not variants:
        return
    p("## Levelling the odometry on the road")
    p()
    for r, l in pairs[:1]:
        p(f"{r['name']}: {'applied' if l['applied'] else 'not applied'}; the odometry raised or lowered "
          f"by {l['rms_height_m']:.3f} m rms (at most {l['max_height_m']:.3f} m, tilts up to "
          f"{l['max_tilt_deg']:.3f} deg) over {l['scans']} scans, from {l['pairs_used']} of "
          f"{l['pairs']} scan pairs; the road's height difference between scans nine sweeps apart "
          f"{l['spread_before_m']:.4f} m -> {l['spread_after_m']:.4f} m (median over their cells); "
          f"the LiDAR's cone found with it {l.get('cone_deg', 0.0):+.3f} deg (reported, not "
          "corrected).")
        p()
    if variants:
        labels = {"0009_scan_on_map_unlevelled": "as it comes (`level_on_road: false`)",
                  "0009_scan_on_map": "levelled (the default)",
                  "0009_scan_on_map_elevation": "levelled, elevations raised by 0.205 deg"}
        p("### The map against each image's own scan (drive 0009)")
        p()
        p("`experiment scan-on-map --size full --lidar-azimuth 90:270`: the map from the rear half of "
          "the sweeps, the front half of each chosen image's own scan placed with KITTI's "
          "calibration. Per band of depth, the map's road height minus the scan's (m, + the map "
          "higher): the median over the images, and in brackets the lowest and highest image. "
          "The odometry between the image and the sweeps of its road shows as an offset that "
          "differs from image to image; a scanner's cone of elevations as an offset that grows "
          "with the depth, alike in every image.")
        p()
        band_keys = sorted({b for _, v in variants for b in v["bands"]})
        p("| odometry | " + " | ".join(f"{lo:g}-{hi:g} m" for lo, hi in band_keys) + " |")
        p("|---|" + "---|" * len(band_keys))
        for name, v in variants:
            cells = []
            for b in band_keys:
                values = list(v["bands"].get(b, {}).values())
                cells.append(f"{median(values):+.3f} ({min(values):+.3f}..{max(values):+.3f})"
                             if values else "-")
            p(f"| {labels[name]} | " + " | ".join(cells) + " |")
        p()
        p("The geometry cost with the scan's points (perfect depth) and with stereo's on the same "
          "map, minimised over all six parameters from KITTI's calibration: where each is lowest.")
        p()
        p("| odometry | points | x (m) | y (m) | z (m) | roll (deg) | pitch (deg) | yaw (deg) |")
        p("|---|---|---|---|---|---|---|---|")
        for name, v in variants:
            for points in ("scan", "stereo"):
                o = v["optima"].get(points)
                if not o:
                    continue
                p(f"| {labels[name]} | {points} | {float(o['optimum_x_m']):+.3f} | "
                  f"{float(o['optimum_y_m']):+.3f} | {float(o['optimum_z_m']):+.3f} | "
                  f"{float(o['optimum_roll_deg']):+.2f} | {float(o['optimum_pitch_deg']):+.2f} | "
                  f"{float(o['optimum_yaw_deg']):+.2f} |")
        p()


def travel_section(out):
    """The travel experiments' agreement at the truth and the calibrations with the travel cost."""
    readings_rows = []
    for drive in ("0013", "0009", "0002"):
        for positions in ("velocity", "velocity-horizontal", "gps"):
            path = os.path.join(out, f"{drive}_travel_{positions}", "travel_direction.csv")
            if not os.path.exists(path):
                continue
            right, down = [], []
            with open(path) as f:
                for row in csv.DictReader(f):
                    if row["trajectory"] == "as loaded":
                        right.append(float(row["right_deg"]))
                        down.append(float(row["down_deg"]))
            if right:
                readings_rows.append(f"| {drive} | {positions} | {len(right)} | {median(right):+.3f} | "
                                     f"{median(down):+.3f} |")
    names = ["0013_from_truth_travel_velocity", "0013_from_truth_travel_velocity-horizontal",
             "0009_from_truth_travel_velocity", "0002_from_truth_travel_velocity"]
    runs = [r for r in (calibration_row(out, n) for n in names) if r]
    seeded = seeded_rows(out, "0013_travel_velocity_seed_")
    if not readings_rows and not runs:
        return
    p = print
    p("### The direction of travel")
    p()
    p("Per pair of images five frames apart, the camera's own direction of travel (its stereo motion) "
      "against the odometry's, seen in the camera through KITTI's calibration (`experiment travel`; "
      "medians over the pairs, the odometry's direction less the camera's, as loaded). Then "
      "calibrations with it as a cost (`costs: {use_travel: true}`).")
    p()
    if readings_rows:
        p("| drive | positions | pairs | to the right (deg) | below (deg) |")
        p("|---|---|---|---|---|")
        for line in readings_rows:
            p(line)
        p()
    if runs or seeded:
        p(calibration_table(runs + seeded))
        p()


def median(values):
    v = sorted(values)
    n = len(v)
    if n == 0:
        return float("nan")
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def sensitivity_minima(path):
    """Per term and axis: the offset of the lowest sample, refined by a parabola through it and
    its neighbours; '*' marks a minimum at the end of the sweep."""
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["selection"] == "informative"]
    if not rows:
        return None, None, []
    images = max(int(r["images"]) for r in rows)
    rows = [r for r in rows if int(r["images"]) == images]
    terms = [t for t in ["f_sum", "edge", "nid", "plane", "geometry"] if t in rows[0]]
    table = []
    for term in terms:
        cells = []
        for axis in AXES:
            pts = sorted((float(r["offset"]), float(r[term])) for r in rows if r["axis"] == axis)
            if not pts:
                cells.append("")
                continue
            i = min(range(len(pts)), key=lambda k: pts[k][1])
            x = pts[i][0]
            if 0 < i < len(pts) - 1:
                (x0, y0), (x1, y1), (x2, y2) = pts[i - 1], pts[i], pts[i + 1]
                d = y0 - 2 * y1 + y2
                if d > 0:
                    x = x1 + 0.5 * (x1 - x0) * (y0 - y2) / d
            end = "*" if i in (0, len(pts) - 1) else ""
            cells.append(f"{x:+.3f}{end}" if UNITS[axis] == "m" else f"{x:+.2f}{end}")
        table.append((term, cells))
    step = None
    x_offsets = sorted({float(r["offset"]) for r in rows if r["axis"] == "x"})
    if len(x_offsets) > 1:
        step = x_offsets[1] - x_offsets[0]
    return images, step, table


def stereo_depth_table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    lines = ["| surface | LiDAR disparity (px) | depth (m) | points | median stereo - LiDAR (px) | (% of the disparity) |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['surface']} | {float(r['band_low_px']):.0f}-{float(r['band_high_px']):.0f} "
                     f"| {float(r['depth_m']):.1f} | {r['points']} | {float(r['median_residual_px']):+.3f} "
                     f"| {float(r['median_residual_percent']):+.2f} |")
    return "\n".join(lines)


def readings(out, drive, name):
    """(how the scans were read, the CSV's rows) of the stereo-depth runs of a drive that wrote NAME."""
    found = []
    for variant, reading in [("", "as published"), ("_elevation", "elevations raised by 0.205 deg")]:
        path = os.path.join(out, f"{drive}_stereo_depth{variant}", name)
        if os.path.exists(path):
            with open(path) as f:
                rows = list(csv.DictReader(f))
            if rows:
                found.append((reading, rows))
    return found


def simulator_section(sim_out):
    """The accuracy experiment on the simulator's default drive, realistic and ideal."""
    parts = [("accuracy_default", "as hard as a real drive (the default: traffic, per-laser gains, "
              "an INS's odometry error, auto-exposure, vignetting)"),
             ("accuracy_ideal", "the same drive with ideal sensors (`simulate --ideal`)")]
    found = [(name, text) for name, text in parts
             if os.path.exists(os.path.join(sim_out, name, "accuracy_summary.csv"))]
    if not found:
        return
    p = print
    p("## Simulated drives")
    p()
    p("`scripts/simulator_accuracy.sh`: the accuracy experiment (`experiment accuracy --size full`) "
      "on the default drive (`straight_crosswalk`, seed 1), 20 calibrations from seeded offsets "
      "within 0.3 m and 3 deg per axis, errors against the simulator's truth. What the simulator "
      "models: [simulator.md](simulator.md). The target: every run within 2 cm and 0.1 deg, the "
      "median within 1 cm and 0.05 deg.")
    p()
    p("Each part is as recent as its run (the `run` column): a part run before a change of the "
      "defaults measured the code of then ([CHANGELOG.md](../CHANGELOG.md) says what changed when).")
    p()
    p("| drive | run | runs | worst (cm, deg) | median (cm, deg) | median per axis x, y, z (cm) | roll, pitch, yaw (deg) | target |")
    p("|---|---|---|---|---|---|---|---|")
    for name, text in found:
        with open(os.path.join(sim_out, name, "accuracy_summary.csv")) as f:
            summary = list(csv.DictReader(f))[0]
        with open(os.path.join(sim_out, name, "accuracy_runs.csv")) as f:
            runs = list(csv.DictReader(f))
        axes = [median([abs(float(r[f"error_{a}"])) for r in runs])
                for a in ("x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg")]
        runs_csv = os.path.join(sim_out, name, "accuracy_runs.csv")
        run = datetime.datetime.fromtimestamp(os.path.getmtime(runs_csv)).strftime("%Y-%m-%d %H:%M")
        p(f"| {text} | {run} | {summary['runs']} "
          f"| {100 * float(summary['worst_translation_m']):.2f}, {float(summary['worst_rotation_deg']):.3f} "
          f"| {100 * float(summary['median_translation_m']):.2f}, {float(summary['median_rotation_deg']):.3f} "
          f"| {100 * axes[0]:.2f}, {100 * axes[1]:.2f}, {100 * axes[2]:.2f} "
          f"| {axes[3]:.3f}, {axes[4]:.3f}, {axes[5]:.3f} | {'met' if summary['target_met'] == 'yes' else 'not met'} |")
    p()


def seeded_rows(out, prefix):
    """The calibration rows of the folders PREFIX1, PREFIX2, ... under OUT, by seed."""
    seeds = sorted((s for s in glob.glob(os.path.join(out, prefix + "*")) if os.path.isdir(s)),
                   key=lambda s: int(s.rsplit("_", 1)[1]))
    rows = [calibration_row(out, os.path.basename(s)) for s in seeds]
    return [r for r in rows if r]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: write_results.py OUT [SIM_OUT] (the folders scripts/real_roads.sh and "
                 "scripts/simulator_accuracy.sh wrote)")
    out = sys.argv[1]
    if not os.path.isdir(out):
        sys.exit(f"write_results.py: {out}: no such folder")
    sim_out = sys.argv[2] if len(sys.argv) == 3 else None
    stamp = datetime.datetime.fromtimestamp(os.path.getmtime(out)).strftime("%Y-%m-%d")
    p = print
    p("# Measured results")
    p()
    p("Written by `scripts/write_results.py` from what `scripts/real_roads.sh` measured "
      f"(last run: {stamp}); do not edit by hand. Errors are against KITTI's own calibration, per "
      "axis of `T_vehicle_cam` in the vehicle frame (x forward, y left, z up), as `calibrate` "
      "reports them. Drive 0013 is calibrated with its scans cropped to the rear half "
      "(`--lidar-azimuth 90:270`), so the LiDAR never sees what the camera sees. Why the "
      "figures are what they are: [real-roads.md](real-roads.md).")
    p()

    p("## Calibrations of real drives")
    p()
    rows = [calibration_row(out, n) for n in ["0013_from_truth", "0009_from_truth", "0002_from_truth"]]
    rows = [r for r in rows if r]
    if rows:
        p("Started at KITTI's calibration (`--init-perturb 0,0`); 0009 with its scans cropped to the "
          "rear half, 0002 (8 m long) with the whole LiDAR. The issue's targets: 0013 within 3 cm and "
          "0.2 deg; 0009, which has almost no paint, doubtful or failed.")
        p()
        p(calibration_table(rows))
        p()
    positions_section(out)
    road_mask_section(out)
    checked = checks_section(out, "0013_from_truth_checked")
    if checked:
        p("### The verdict's checks on drive 0013, started at KITTI's calibration")
        p()
        p("`calibrate` as a user runs it, with its self-checks (three starts, the right camera on its "
          "own, every other image against the rest; [verdict.md](verdict.md)) and a time budget of "
          "3600 s so that every check runs beside other work; the verdict reads no ground truth.")
        p()
        for line in checked:
            p(line)
        p()
    seed_rows = seeded_rows(out, "0013_seed_")
    if seed_rows:
        m = [r["m"] for r in seed_rows]
        d = [r["deg"] for r in seed_rows]
        p(f"### Drive 0013 from {len(seed_rows)} seeded starts within 0.3 m and 3 deg")
        p()
        p(f"Median error {median(m):.3f} m and {median(d):.2f} deg, worst {max(m):.3f} m and "
          f"{max(d):.2f} deg (the target: all within 5 cm and 0.3 deg, the median within 2 cm and "
          "0.1 deg, over 20 starts).")
        p()
        p(calibration_table(seed_rows))
        p()
    unlevelled = [calibration_row(out, n) for n in ["0013_from_truth", "0013_from_truth_unlevelled"]]
    unlevelled = [r for r in unlevelled if r]
    if len(unlevelled) == 2:
        p("### From KITTI's calibration, levelled on the road and as the odometry comes")
        p()
        p("Drive 0013 with the odometry levelled on the road (the default) and without "
          "(`map: {level_on_road: false}`).")
        p()
        p(calibration_table(unlevelled))
        p()
    variants = [calibration_row(out, n) for n in
                ["0013_from_truth", "0013_from_truth_elevation", "0013_from_truth_elevation_pitch_registration",
                 "0009_from_truth", "0009_from_truth_elevation_pitch_registration",
                 "0002_from_truth", "0002_from_truth_elevation", "0002_from_truth_elevation_pitch_registration"]]
    variants = [r for r in variants if r]
    if any(r["name"].endswith("_elevation") for r in variants):
        p("### From KITTI's calibration, the scans read as published and corrected")
        p()
        p("As published; with every point's elevation raised by 0.205 deg "
          "(`--kitti-elevation-correction 0.205`, the HDL-64E's error the LiDAR-odometry literature "
          "finds); and, on 0013 and 0009, so corrected with the scans registered to each other, the pitch of "
          "the correction applied and not its heading (`map: {register_scans: true, "
          "register_scans_heading: false}`).")
        p()
        p(calibration_table(variants))
        p()
        corrected = seeded_rows(out, "0013_elevation_pitch_registration_seed_")
        plain = {r["name"].rsplit("_", 1)[1]: r for r in seed_rows}
        if corrected:
            m = [r["m"] for r in corrected]
            d = [r["deg"] for r in corrected]
            p(f"Drive 0013 so corrected and registered from {len(corrected)} of the seeded starts above: "
              f"median error {median(m):.3f} m and {median(d):.2f} deg, worst {max(m):.3f} m and "
              f"{max(d):.2f} deg; the same starts as published: "
              + ", ".join(f"seed {r['name'].rsplit('_', 1)[1]} {plain[r['name'].rsplit('_', 1)[1]]['m']:.3f} m "
                          f"and {plain[r['name'].rsplit('_', 1)[1]]['deg']:.2f} deg"
                          for r in corrected if r["name"].rsplit("_", 1)[1] in plain) + ".")
            p()
            p(calibration_table(corrected))
            p()
        rows = rows + [r for r in variants
                       if r["name"] not in ("0013_from_truth", "0009_from_truth", "0002_from_truth")]
    travel_section(out)
    registrations = [(r["name"], r["registration"]) for r in rows + seed_rows if r["registration"]]
    for name, reg in registrations[:1]:
        p("### Scan registration")
        p()
        p(f"{name}: from {reg['pairs_used']} of {reg['pairs']} scan pairs, {reg['heading_deg']:+.3f} deg "
          f"heading and {reg['pitch_deg']:+.3f} deg pitch; the map's spread {reg['spread_before_m']:.3f} m "
          f"-> {reg['spread_after_m']:.3f} m; applied: {reg['applied']}.")
        p()

    levelling_section(out, rows + seed_rows)

    sensitivity = os.path.join(out, "0013_sensitivity", "sensitivity.csv")
    if os.path.exists(sensitivity):
        images, step, table = sensitivity_minima(sensitivity)
        p("## Where each cost is lowest around KITTI's calibration (drive 0013)")
        p()
        p(f"Each axis swept alone (`experiment sensitivity --size full`, {images} informative images, "
          f"steps of {step:.2f} m and a tenth of the rotation range), the minimum refined by a "
          "parabola through its neighbours; * marks a minimum at the end of the sweep (+-0.3 m, "
          "+-3 deg). 0 everywhere would be the truth. The issue's target: f_sum's within 2 cm and "
          "0.1 deg on every axis the road constrains.")
        p()
        p("| cost | x (m) | y (m) | z (m) | roll (deg) | pitch (deg) | yaw (deg) |")
        p("|---|---|---|---|---|---|---|")
        for term, cells in table:
            p(f"| {term} | " + " | ".join(cells) + " |")
        p()

    stereo = os.path.join(out, "0013_stereo")
    if os.path.exists(os.path.join(stereo, "stereo_relative.csv")):
        with open(os.path.join(stereo, "stereo_table.csv")) as f:
            table = list(csv.DictReader(f))
        with open(os.path.join(stereo, "stereo_summary.csv")) as f:
            cameras = list(csv.DictReader(f))
        with open(os.path.join(stereo, "stereo_relative.csv")) as f:
            relative = list(csv.DictReader(f))[0]
        p("## Left and right camera calibrated independently (drive 0013)")
        p()
        p("`experiment stereo --size full --camera 0 --lidar-azimuth 90:270`: each camera of the grey "
          "pair calibrated on its own from KITTI's calibration; their difference in `T_vehicle_cam` "
          "against the known baseline (the paper's Table I). The issue's target: within 2 cm and 0.1 deg.")
        p()
        p("| row | x (m) | y (m) | z (m) | roll (deg) | pitch (deg) | yaw (deg) |")
        p("|---|---|---|---|---|---|---|")
        for r in table:
            p(f"| {r['row']} | {float(r['x_m']):+.4f} | {float(r['y_m']):+.4f} | {float(r['z_m']):+.4f} "
              f"| {float(r['roll_deg']):+.3f} | {float(r['pitch_deg']):+.3f} | {float(r['yaw_deg']):+.3f} |")
        p()
        errors = "; ".join(f"{c['camera']} {float(c['translation_error_vs_truth_m']):.3f} m and "
                           f"{float(c['rotation_error_vs_truth_deg']):.2f} deg"
                           for c in cameras if c.get("translation_error_vs_truth_m"))
        p(f"As one rigid transform between the two cameras, off the baseline by "
          f"{float(relative['translation_error_m']):.4f} m and {float(relative['rotation_error_deg']):.3f} deg. "
          f"Each against KITTI's calibration: {errors}.")
        p()

    for drive in ["0002", "0009", "0013"]:
        path = os.path.join(out, f"{drive}_stereo_depth", "stereo_depth.csv")
        if not os.path.exists(path):
            continue
        lidar = "its scans the rear half, as KITTI's data holds them" if drive == "0013" else "whole LiDAR"
        p(f"## Stereo depth against the LiDAR's (drive {drive}, {lidar})")
        p()
        p("Each frame's own scan projected with KITTI's calibration, against the disparity "
          "`calibrate` computes (`experiment stereo-depth --size full`); a positive residual is a "
          "depth stereo finds too short.")
        p()
        p(stereo_depth_table(path))
        p()
        plane_rows = [(reading, r) for reading, rs in readings(out, drive, "stereo_depth_planes.csv") for r in rs]
        if plane_rows:
            p("The road plane per frame, from stereo, against the plane through the scan's road "
              "points 5-25 m ahead: 'disparity' fitted to SGBM's disparity, 'photometric' the same "
              "refined on the pair's intensities (what the calibration uses); medians over the frames, "
              "the height the camera's above the road (stereo minus scan), pitch and roll of stereo's "
              "plane against the scan's (about the camera's x and z axes).")
            p()
            p("| scans | plane | frames | height (mm) | pitch (deg) | roll (deg) |")
            p("|---|---|---|---|---|---|")
            for reading in dict.fromkeys(r for r, _ in plane_rows):
                for method in dict.fromkeys(row.get("method", "disparity") for _, row in plane_rows):
                    rs = [row for r, row in plane_rows if r == reading and row.get("method", "disparity") == method]
                    if not rs:
                        continue
                    h = median([float(r["height_difference_m"]) for r in rs])
                    pitch = median([float(r["pitch_difference_deg"]) for r in rs])
                    roll = median([float(r["roll_difference_deg"]) for r in rs])
                    p(f"| {reading} | {method} | {len(rs)} | {1000 * h:+.1f} | {pitch:+.3f} | {roll:+.3f} |")
            p()
        slope_rows = readings(out, drive, "stereo_depth_road_slopes.csv")
        if slope_rows:
            p("The road in each scan, 5-25 m ahead of the LiDAR against 5-25 m behind it (within 4 m of "
              "its path), as a median over the scans; a scanner whose elevations are all off by one "
              "angle makes the two slopes differ by twice that angle. Stereo's road plane (SGBM's), "
              "carried into the LiDAR's frame with KITTI's calibration, against the road behind: the "
              "pitch a calibration that sees only the road behind the car finds at KITTI's calibration.")
            p()
            p("| scans | scans compared | slope ahead (deg) | slope behind (deg) | ahead - behind (deg) "
              "| stereo - behind (deg) |")
            p("|---|---|---|---|---|---|")
            for reading, rs in slope_rows:
                def column(name):
                    values = [float(r[name]) for r in rs if r.get(name, "") != ""]
                    return f"{median(values):+.3f}" if values else "-"
                p(f"| {reading} | {len(rs)} | {column('slope_ahead_deg')} | {column('slope_behind_deg')} "
                  f"| {column('difference_deg')} | {column('stereo_minus_behind_deg')} |")
            p()

    if sim_out:
        simulator_section(sim_out)


if __name__ == "__main__":
    main()
