# The bundled humanoid on both feet, distributing for the least joint torque
# (each joint's torque relative to its URDF effort limit) instead of the least
# ankle effort: the knees and hips, not only the ankles, weigh in.
#
#   forcedist solve examples/stacks/humanoid/joint_torque.yaml \
#       --motion build/motions/humanoid_reaching.csv
reference_point: [0, 0, 0]
robot: {urdf: ../../models/humanoid/humanoid.urdf}
contacts:
  - name: left_foot
    type: polygon
    link: left_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.7
  - name: right_foot
    type: polygon
    link: right_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.7
objectives:
  - {type: joint_torque, weight: 1.0}
  - {type: force_norm, weight: 1.0e-6}   # a unique split of each foot's load over its corners
solver: {type: interior_point}
