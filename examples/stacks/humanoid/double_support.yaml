# The bundled humanoid (examples/models/humanoid) standing on both feet: the
# paper's double-support stack, with the feet on the robot's links. Each foot
# frame sits on the sole under the ankle (8 cm below the ankle joints, whose
# origin is the effort point); the desired wrench comes from the motion's
# inverse dynamics, and every solution carries the joint torques.
#
#   forcedist solve examples/stacks/humanoid/double_support.yaml \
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
    effort_point: {joint: left_ankle_roll}
  - name: right_foot
    type: polygon
    link: right_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.7
    effort_point: {joint: right_ankle_roll}
objectives:
  - {type: ankle_effort, weight: 1.0}
solver: {type: interior_point}
