map: {min_path_ahead_m: 0}
optimizer: {max_evaluations_per_level: 5, translation_bound_m: 1.2,
            rotation_bound_deg: 9, along_road_probe: false, significant_rise: 40,
            along_road_fit: false}
render: {ray_cast: true, visibility_oversampling: 1.25}
costs: {preset: paper, plane_form: absolute}
