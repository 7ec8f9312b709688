road_mask_fill_holes: 1
