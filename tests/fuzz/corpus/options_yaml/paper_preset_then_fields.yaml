costs: {preset: paper, k_edge: 0, edges: paint, plane_form: signed_sum}
