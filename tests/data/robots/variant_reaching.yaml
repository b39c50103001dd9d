# Scenario (a)'s motion, 2 s, on the test suite's variant humanoid: another
# robot's names, spheres for soles, mimic joints, links without inertials.
stack: variant_double_support.yaml
duration: 2.0           # s
step: 0.001             # s: control and simulation at 1 kHz
world:
  ground_friction: 0.9
initial:
  posture:    # rad; unnamed joints start at 0
    h2_left_hip_pitch: -0.35
    h2_left_knee: 0.7
    h2_left_ankle_pitch: -0.35
    h2_right_hip_pitch: -0.35
    h2_right_knee: 0.7
    h2_right_ankle_pitch: -0.35
    h2_left_shoulder_roll: 0.15
    h2_right_shoulder_roll: -0.15
    h2_left_elbow: -0.5
    h2_right_elbow: -0.5
  contacts:             # where each contact frame of the stack starts (world)
    left_foot: {position: [0, 0.09, 0]}
    right_foot: {position: [0, -0.09, 0]}
motion:
  com:                  # offsets of the CoM from where it starts (m), smoothly on and off
    - {offset: [0, 0.05, 0], start: 0.5, end: 3.0, ramp: 1.0}
    - {offset: [0, -0.05, 0], start: 3.0, end: 5.5, ramp: 1.0}
    - {offset: [0.04, 0, -0.04], start: 5.5, end: 9.5, ramp: 1.5}
  points:               # link points moved by offsets (world, m)
    - link: h2_right_hand
      point: [0, 0, -0.1]
      windows: [{offset: [0.30, -0.05, 0.30], start: 5.5, end: 9.5, ramp: 1.5}]
tracker:
  upright_link: h2_torso
criteria:
  normal_force_rms: 0.03   # of body weight, per contact
  cop_rms: 0.010           # m
  slip: 0.001              # m
  tilt_deg: 0.5
