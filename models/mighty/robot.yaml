# mighty (the paper's robot): what drake_limit_walk needs beyond mighty.sdf.
# Fields: drake_limit_walk/robot/description.py; how to add a robot: docs/robots.md.
name: mighty
model: mighty.sdf
fixed_arms_model: mighty_fixed_arms.sdf
root_body: body
left:
  leg:
    hip_pitch: left_hip_flexion_joint
    hip_roll: left_hip_abduction_joint
    hip_yaw: left_knee_rotation_joint
    knee: left_knee_flexion_joint
    ankle_pitch: left_ankle_flexion_joint
    ankle_roll: left_ankle_abduction_joint
  arm: [left_shoulder_flexion_joint, left_shoulder_abduction_joint, left_elbow_rotation_joint, left_elbow_flexion_joint]
  sole: left_sole
  corners: [left_sole_corner_fl, left_sole_corner_fr, left_sole_corner_bl, left_sole_corner_br]
  leg_collision: [left_shin_box, left_foot_box, left_sole_corner_fl_sphere, left_sole_corner_fr_sphere, left_sole_corner_bl_sphere, left_sole_corner_br_sphere]
right:
  leg:
    hip_pitch: right_hip_flexion_joint
    hip_roll: right_hip_abduction_joint
    hip_yaw: right_knee_rotation_joint
    knee: right_knee_flexion_joint
    ankle_pitch: right_ankle_flexion_joint
    ankle_roll: right_ankle_abduction_joint
  arm: [right_shoulder_flexion_joint, right_shoulder_abduction_joint, right_elbow_rotation_joint, right_elbow_flexion_joint]
  sole: right_sole
  corners: [right_sole_corner_fl, right_sole_corner_fr, right_sole_corner_bl, right_sole_corner_br]
  leg_collision: [right_shin_box, right_foot_box, right_sole_corner_fl_sphere, right_sole_corner_fr_sphere, right_sole_corner_bl_sphere, right_sole_corner_br_sphere]
# The standing-posture solvers' start: hip and ankle pitch at half the knee angle, all
# positive (mighty's axes); the torso 6 cm above the COM target; the workspace search's torso
# at 0.30 m, its COM guess at (0.03, 0, 0.25) m.
standing_seed: {hip_pitch: 0.5, knee: 1.0, ankle_pitch: 0.5, base_above_com: 0.06, base_height: 0.30,
                com_x: 0.03, com_height: 0.25}
# The COM heights a scenario may ask for [m] (typo bounds; refz may be out of reach).
com_height_bounds: {initial: [0.1, 0.4], refz: [0.05, 0.6]}
