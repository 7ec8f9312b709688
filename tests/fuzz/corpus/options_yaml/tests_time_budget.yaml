optimizer: {max_evaluations_per_level: 25, along_road_probe: false,
            along_road_fit: false}
checks: {time_budget_s: 0}
