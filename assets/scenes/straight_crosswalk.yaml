# A straight urban road with a zebra crossing (roadcalib simulate --scene THIS --out DIR).
# Road coordinates: s along the centreline from its start (metres), d to the left of it.
# Schema: see render/sim/scene_description.h; every field but name and road is optional.
name: straight_crosswalk
seed: 11
road:
  centerline:
    - straight_m: 120
  width_left_m: 5.5        # two lanes of 3.5 m plus a 2 m parking strip per side
  width_right_m: 5.5
  curb_height_m: 0.15
  sidewalk_width_m: 3.0
  paint_thickness_m: 0.002   # markings are solid slabs (thermoplastic: 1.5-3 mm)
drive_offset_m: -1.75      # the vehicle keeps to the right lane
lines:
  - {offset_m: 0.0, width_m: 0.15, dashed: true, dash_m: 3.0, gap_m: 5.0}
  - {offset_m: -3.5, width_m: 0.15}
  - {offset_m: 3.5, width_m: 0.15}
crosswalks:
  - {at_m: 60.0, depth_m: 4.0, stripe_m: 0.5, gap_m: 0.5}
stop_lines:
  - {at_m: 56.6, width_m: 0.4, from_offset_m: -3.5, to_offset_m: 0.0}
  - {at_m: 65.0, width_m: 0.4, from_offset_m: 0.0, to_offset_m: 3.5}
arrows:
  - {at_m: 40.0, offset_m: -1.75, length_m: 5.0, kind: straight}
  - {at_m: 78.0, offset_m: -1.75, length_m: 5.0, kind: left}
  - {at_m: 75.0, offset_m: 1.75, length_m: 5.0, kind: straight, reverse: true}
buildings:
  setback_m: 0.5
  height_m: [6, 18]
  width_m: [8, 20]
  gap_m: [1, 6]
  depth_m: 10
poles: {spacing_m: 25, phase_m: 12, height_m: 6}
trees: {spacing_m: 14, phase_m: 5, trunk_height_m: 2.5, crown_radius_m: 1.6}
parked:
  - {at_m: 22, side: right}
  - {at_m: 31, side: right, length_m: 6.0, height_m: 2.2}
  - {at_m: 48, side: left}
  - {at_m: 88, side: right}
  - {at_m: 100, side: left, length_m: 4.0}
# Traffic (the drive starts at 5 m at 10 m/s): a car follows 18 m behind in the lane, another
# drives 28 m ahead, one comes the other way, and one catches up from behind, pulls out once the
# oncoming car has passed and overtakes (render/sim/scene_description.h, MovingCar).
traffic:
  - {at_m: -13, offset_m: -1.75, speed_mps: 10.0}
  - {at_m: 33, offset_m: -1.75, speed_mps: 10.5, height_m: 1.6}
  - {at_m: 40, offset_m: 1.75, speed_mps: -14.0, length_m: 4.8}
  - {at_m: -45, offset_m: -1.75, speed_mps: 18.0, height_m: 1.4, change_at_s: 2.9, change_to_m: 1.75}
sun: {azimuth_deg: 125, elevation_deg: 35}
