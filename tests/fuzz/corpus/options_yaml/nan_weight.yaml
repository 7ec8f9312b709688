costs: {k_edge: .nan}
