# The straight_crosswalk road with nothing across it: solid lines only, no zebra crossing, stop
# lines, dashes or arrows, so that nothing on the road fixes the camera along it. A drive built
# to fail along x: the verdict must not call its result usable when x is off (roadcalib simulate
# --scene THIS --out DIR; roadcalib experiment verdict --drive DIR).
# Road coordinates: s along the centreline from its start (metres), d to the left of it.
# Schema: see render/sim/scene_description.h; every field but name and road is optional.
name: straight_solid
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
  - {offset_m: 0.0, width_m: 0.15}
  - {offset_m: -3.5, width_m: 0.15}
  - {offset_m: 3.5, width_m: 0.15}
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
sun: {azimuth_deg: 125, elevation_deg: 35}
