costs:
  preset: default          # default | paper; applied first, the other keys refine it
  k_edge: 1.0              # weights (0 to 1e6) of f_sum = k_edge f_edge + k_nid f_NID + k_plane f_plane
  k_nid: 100.0             #   + k_geometry f_geometry
  k_plane: 10.0
  k_geometry: 300.0
  use_edge: true           # switch a term off
  use_nid: true
  use_plane: true
  use_geometry: true       # stereo's points on the LiDAR map's surface (beyond the paper; docs/real-roads.md)
  geometry_truncation_m: 0.15  # a stereo point farther than this from the map counts as this far
  geometry_max_depth_m: 25     # stereo points farther away are left out (depth noise grows as z^2)
  geometry_max_height_m: 2.0   # ... and those higher above the road plane (the LiDAR does not see them)
  edges: gradient          # gradient | canny | paint: LiDAR edges weighted by gradient, Canny's binary edges, or paint on both sides
  edge_normalise: true     # false: the paper's raw edge sum (eq. 8)
  camera_marking_edges: false  # true: the camera's edges of its paint only (docs/real-roads.md)
  plane_form: huber        # huber | absolute | signed_sum (the paper's eq. 10)
  edge_border_px: 2        # LiDAR edges this close to the render's empty pixels are ignored
  edge_gap_close_px: 0     # > 0: gaps in the render up to twice this wide count as covered for that border
  nid_smoothed_render: true  # NID compares the image with the render smoothed as the edges are (false: as drawn)
render:
  blend: false             # true: blend each pixel's intensity from all of its surface's discs
  ray_cast: false          # true: Embree ray casting for every evaluation (about twice as slow a calibration)
  visibility_oversampling: 1.5  # 1 to 2: rays a render pixel, each way, of the ray cast that finds the visible set
optimizer:
  algorithm: LN_NELDERMEAD # any NLopt name: LN_SBPLX, LN_BOBYQA, GN_DIRECT_L, ...
  max_evaluations_per_level: 200   # an example: one count for every level (defaults 250, 200, 120)
  restarts_from_cost_curves: 1     # how often a cost-curve sample below the optimum restarts the search; 0: never
  along_road_probe: true   # false: skip the probe of f_sum along x over the search bounds
  along_road_fit: true     # false: skip the fit along the road and keep the simplex's x
  significant_rise: 0.5    # the rise of f_sum that counts (below)
  translation_bound_m: 0.6 # how far from the initial guess the search may go, per axis
  rotation_bound_deg: 6
map:
  disc_radius_factor: 0.75   # a map point's disc radius over the mean spacing of the points around it
  keep_marking_relief: true  # keep the millimetres that paint stands above the asphalt when snapping
  min_path_ahead_m: 30       # road that must be driven after an image for it to be chosen
  remove_moving_objects: true  # drop what other sweeps see through (trails of moving vehicles)
  normalise_laser_gains: true  # scale each laser's intensities to its LiDAR's median on the road
  register_scans: false      # correct the odometry's direction in the LiDAR frame by registering scan pairs (GICP)
  register_scans_heading: true  # false: apply only the pitch of that correction (its heading rests on the verges)
  level_on_road: true        # raise or lower the odometry at every scan so that the scans' road agrees (docs/real-roads.md)
  intensity_radius_m: 0      # > 0 (up to 0.5): each point's intensity averaged within this radius
  stretch_road_intensity: false  # the road map's 1st..99.5th intensity percentile to 0..1
checks:                    # the verdict's self-checks (docs/verdict.md)
  starts: 3                # calibrations from different starts, the initial guess among them
  start_offset_m: 0.1      # the other starts: seeded offsets within these per axis
  start_offset_deg: 1.0
  stereo: true             # the stereo partner calibrated on its own
  split: true              # each half of the images calibrated
  time_budget_s: 1800      # a check that would end later than this after the start does not run
images: 5                  # number of images K
random_selection: false    # choose the images at random (the paper's ablation)
road_mask_fill_holes: 0    # holes the road surrounds, up to this fraction of the image, become road
