costs: &c {k_edge: 2}
map: {min_path_ahead_m: 10}
render: {blend: true}
check: *c
