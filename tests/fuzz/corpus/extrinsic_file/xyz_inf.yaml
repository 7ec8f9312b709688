T_cam_vehicle: {xyz_m: [.inf, 0, 0], rpy_deg: [0, 0, 0]}
