T_cam_vehicle: {xyz_m: [0, 0, 0], xyz_m: [1, 1, 1], rpy_deg: [0, 0, 0]}
