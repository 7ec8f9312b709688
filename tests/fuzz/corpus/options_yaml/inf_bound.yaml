optimizer: {translation_bound_m: .inf}
