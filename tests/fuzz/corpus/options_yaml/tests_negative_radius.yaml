map:
  disc_radius_factor: -1
