# A road that curves left, with a side road joining from the right (a T junction).
# Schema: see render/sim/scene_description.h.
name: curved_junction
seed: 23
road:
  centerline:
    - straight_m: 35
    - arc: {radius_m: 50, angle_deg: 45}   # positive angles turn left
    - straight_m: 46
  width_left_m: 5.5
  width_right_m: 5.5
  curb_height_m: 0.15
  sidewalk_width_m: 3.0
  paint_thickness_m: 0.002   # markings are solid slabs (thermoplastic: 1.5-3 mm)
drive_offset_m: -1.75
lines:
  - {offset_m: 0.0, width_m: 0.15, dashed: true, dash_m: 3.0, gap_m: 5.0, to_m: 30}
  - {offset_m: 0.1, width_m: 0.12, from_m: 30}     # double solid centre line through the bend
  - {offset_m: -0.1, width_m: 0.12, from_m: 30}
  - {offset_m: -3.5, width_m: 0.15}
  - {offset_m: 3.5, width_m: 0.15}
junctions:
  - {at_m: 98, side: right, width_m: 10, length_m: 35}
stop_lines:
  - {at_m: 20.0, width_m: 0.4, from_offset_m: -3.5, to_offset_m: 0.0}
arrows:
  - {at_m: 12.0, offset_m: -1.75, length_m: 5.0, kind: straight}
  - {at_m: 84.0, offset_m: -1.75, length_m: 5.0, kind: right}
  - {at_m: 60.0, offset_m: 1.75, length_m: 5.0, kind: straight, reverse: true}
crosswalks:
  - {at_m: 23.0, depth_m: 3.5, stripe_m: 0.5, gap_m: 0.6}
buildings:
  setback_m: 1.0
  height_m: [5, 14]
  width_m: [10, 24]
  gap_m: [2, 8]
  depth_m: 12
poles: {spacing_m: 22, phase_m: 8, height_m: 7}
trees: {spacing_m: 11, phase_m: 3, trunk_height_m: 2.2, crown_radius_m: 1.8}
parked:
  - {at_m: 45, side: right}
  - {at_m: 70, side: left, length_m: 5.0}
  - {at_m: 110, side: left}
sun: {azimuth_deg: 200, elevation_deg: 40}
