optimizer: {max_evaluations_per_level: -5}
