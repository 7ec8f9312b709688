T_cam_vehicle: {xyz_m: [1, 2
