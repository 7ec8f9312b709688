a: &xyz [0.1, 0.2, 0.3]
T_cam_vehicle: {xyz_m: *xyz, rpy_deg: *xyz}
