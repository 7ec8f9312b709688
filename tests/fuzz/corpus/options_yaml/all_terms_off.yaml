costs: {use_edge: false, use_nid: false, use_plane: false, use_geometry: false}
