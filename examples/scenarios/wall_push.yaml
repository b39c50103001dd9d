# Scenario (c): the bundled humanoid stands facing a wall with both palms on
# it and leans into it, pushing, then straightens up again. DART's contact
# forces must agree with the four-contact plan.
#
#   forcedist simulate examples/scenarios/wall_push.yaml --plot build/c.svg
stack: ../stacks/humanoid/wall_push.yaml
duration: 10.0
step: 0.001
world:
  ground_friction: 0.9
  boxes:
    - {name: wall, position: [0.48, 0, 1.0], size: [0.2, 2.0, 2.0], friction: 0.6}
initial:
  posture:
    left_hip_pitch: -0.35
    left_knee: 0.7
    left_ankle_pitch: -0.35
    right_hip_pitch: -0.35
    right_knee: 0.7
    right_ankle_pitch: -0.35
    left_shoulder_pitch: -1.4
    right_shoulder_pitch: -1.4
    left_elbow: -0.6
    right_elbow: -0.6
  contacts:
    left_foot: {position: [0, 0.09, 0]}
    right_foot: {position: [0, -0.09, 0]}
    # The palms on the wall's face (x = 0.38), their frames' z towards the robot.
    left_hand: {position: [0.38, 0.22, 1.15], rpy: [0, -1.5707963267948966, 0]}
    right_hand: {position: [0.38, -0.22, 1.15], rpy: [0, -1.5707963267948966, 0]}
motion:
  com:
    - {offset: [0.12, 0, -0.03], start: 1.0, end: 9.0, ramp: 2.5}
tracker:
  upright_link: torso
criteria:
  normal_force_rms: 0.03
  cop_rms: 0.010
  slip: 0.001
  tilt_deg: 0.5
