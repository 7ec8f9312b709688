costs: {k_nid: 10, k_nid: 20}
