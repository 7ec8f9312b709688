costs: {use_edge: maybe, k_nid: ten}
random_selection: 2
