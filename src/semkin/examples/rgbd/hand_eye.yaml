# Hand-eye calibration of the simulated wrist camera (semkin.robot.description: camera_offset_m):
# tool0_T_camera, the colour optical frame (z forward, x right, y down) in the UR flange frame tool0.
# position: m; quaternion: w, x, y, z. Format: README, "A real UR5e".
frame: camera_color_optical_frame
parent: tool0
position: [0.0700, 0.0000, 0.0400]
quaternion: [1.0, 0.0, 0.0, 0.0]
