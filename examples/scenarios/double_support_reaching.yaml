# Scenario (a): the bundled humanoid on both feet sways its CoM from foot to
# foot, leans forward and reaches with its right hand, then returns; DART's
# contact forces must agree with the double-support distribution.
#
#   forcedist simulate examples/scenarios/double_support_reaching.yaml --plot build/a.svg
stack: ../stacks/humanoid/double_support.yaml
duration: 10.0          # s
step: 0.001             # s: control and simulation at 1 kHz
world:
  ground_friction: 0.9
initial:
  posture: &standing    # rad; unnamed joints start at 0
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
  contacts:             # where each contact frame of the stack starts (world)
    left_foot: {position: [0, 0.09, 0]}
    right_foot: {position: [0, -0.09, 0]}
motion:
  com:                  # offsets of the CoM from where it starts (m), smoothly on and off
    - {offset: [0, 0.05, 0], start: 0.5, end: 3.0, ramp: 1.0}
    - {offset: [0, -0.05, 0], start: 3.0, end: 5.5, ramp: 1.0}
    - {offset: [0.04, 0, -0.04], start: 5.5, end: 9.5, ramp: 1.5}
  points:               # link points moved by offsets (world, m)
    - link: right_hand
      point: [0, 0, -0.1]
      windows: [{offset: [0.30, -0.05, 0.30], start: 5.5, end: 9.5, ramp: 1.5}]
tracker:
  upright_link: torso
criteria:
  normal_force_rms: 0.03   # of body weight, per contact
  cop_rms: 0.010           # m
  slip: 0.001              # m
  tilt_deg: 0.5
