map:
  remove_moving_objects: false
