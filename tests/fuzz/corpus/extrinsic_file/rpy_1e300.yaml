T_cam_vehicle: {xyz_m: [0, 0, 0], rpy_deg: [1e300, 0, 0]}
