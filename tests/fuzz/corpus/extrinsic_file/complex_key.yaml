? [a, b]
: 1
? [c, d]
: 2
T_cam_vehicle: {xyz_m: [0, 0, 0], rpy_deg: [0, 0, 0]}
