# Negative control of scenario (b): the same motion on a slippery table
# (friction 0.1) while the stack still plans with the palm's friction of 0.3.
# The plan asks the palm for shear the table cannot give: the hand slips, and
# the run must fail on right_hand.slip (exit 3).
#
#   forcedist simulate examples/scenarios/negative_controls/slippery_table.yaml
stack: ../../stacks/humanoid/hand_on_table.yaml
duration: 10.0
step: 0.001
world:
  ground_friction: 0.9
  boxes:
    - {name: table, position: [0.55, -0.2, 0.425], size: [0.4, 0.6, 0.85], friction: 0.1}
initial:
  posture:
    left_hip_pitch: -0.35
    left_knee: 0.7
    left_ankle_pitch: -0.35
    right_hip_pitch: -0.35
    right_knee: 0.7
    right_ankle_pitch: -0.35
    left_shoulder_roll: 0.15
    right_shoulder_pitch: -0.8
    right_shoulder_roll: -0.15
    left_elbow: -0.5
    right_elbow: -0.5
  contacts:
    left_foot: {position: [0, 0.09, 0]}
    right_foot: {position: [0, -0.09, 0]}
    right_hand: {position: [0.40, -0.22, 0.85]}   # the palm on the table's top
motion:
  com:
    - {offset: [0.08, 0, -0.03], start: 1.0, end: 9.0, ramp: 2.5}
  points:
    - link: left_hand
      point: [0, 0, -0.1]
      windows: [{offset: [0.40, 0.05, 0.30], start: 1.0, end: 9.0, ramp: 2.5}]
tracker:
  upright_link: torso
criteria:
  normal_force_rms: 0.03
  cop_rms: 0.010
  slip: 0.001
  tilt_deg: 0.5
