# The whole-body reaching motion of the bundled humanoid, for
# forcedist_generate_robot_motion (see its header comment). Every name here is
# the model's own: give another humanoid's links, joints and posture to get
# the same motion for it.
urdf: ../models/humanoid/humanoid.urdf
duration: 45.8          # s
rate: 100               # Hz
reference_point: [0, 0, 0]
# Links held still on the ground, each with its sole (link frame): the centre
# and the rectangle's size (length along link x, width along y), for the ZMP check.
feet:
  - {link: left_foot, sole_center: [0.035, 0, -0.08], sole_size: [0.22, 0.12]}
  - {link: right_foot, sole_center: [0.035, 0, -0.08], sole_size: [0.22, 0.12]}
# The standing posture (rad); unnamed joints start at 0. The feet's poses and
# the hands' rest positions are taken in it.
posture:
  left_hip_pitch: -0.35
  left_knee: 0.7
  left_ankle_pitch: -0.35
  right_hip_pitch: -0.35
  right_knee: 0.7
  right_ankle_pitch: -0.35
  left_shoulder_roll: 0.15
  right_shoulder_roll: -0.15
  left_elbow: -0.5
  right_elbow: -0.5
# The root link's motion relative to its standing pose: a lateral sway, a
# forward lean while reaching, a squat and rise, and a torso twist (m, rad).
base:
  sway: 0.05            # amplitude of the lateral sway, m
  lean: 0.025           # forward shift while reaching, m
  squat: 0.08           # depth of the squat, m
  pitch: 0.12           # forward pitch while reaching, rad
  yaw: 0.15             # amplitude of the twist, rad
# Hands: a point of each link (link frame) moved from its rest position by
# `reach` (world, m) over [start, end] s, with smooth ramps of `ramp` s.
hands:
  - {link: right_hand, point: [0, 0, -0.1], reach: [0.38, -0.05, 0.25], start: 6.0, end: 20.0, ramp: 2.5}
  - {link: left_hand, point: [0, 0, -0.1], reach: [0.32, 0.10, 0.15], start: 24.0, end: 36.0, ramp: 2.0}
  - {link: right_hand, point: [0, 0, -0.1], reach: [0.25, 0.15, 0.35], start: 38.0, end: 44.0, ramp: 1.2}
