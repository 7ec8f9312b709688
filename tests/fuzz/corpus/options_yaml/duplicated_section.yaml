map:
  remove_moving_objects: false
map:
  level_on_road: false
