T_cam_vehicle: {xyz_m: [-0.31, 0.72, -1.09], rpy_deg: [7.0, -89.5, 83.2]}
