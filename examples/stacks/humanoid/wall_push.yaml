# The bundled humanoid on both feet with both palms on a wall in front of it:
# each hand is a point contact at the palm's centre whose frame's z is the
# wall's normal (the palm's face towards the wall), carrying up to 300 N. As in
# hand_on_table.yaml, a force-norm term keeps the shear where it is needed and
# the friction the plan assumes stays well below the world's.
reference_point: [0, 0, 0]
robot: {urdf: ../../models/humanoid/humanoid.urdf}
contacts:
  - name: left_foot
    type: polygon
    link: left_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.5
    effort_point: {joint: left_ankle_roll}
  - name: right_foot
    type: polygon
    link: right_foot
    offset: {position: [0, 0, -0.08]}
    rectangle: [0.22, 0.12]
    rectangle_center: [0.035, 0.0]
    friction: 0.5
    effort_point: {joint: right_ankle_roll}
  - name: left_hand
    type: point
    link: left_hand
    offset: {position: [0, 0, -0.1]}
    friction: 0.3
    max_normal_force: 300
  - name: right_hand
    type: point
    link: right_hand
    offset: {position: [0, 0, -0.1]}
    friction: 0.3
    max_normal_force: 300
objectives:
  - {type: ankle_effort, weight: 1.0}
  - {type: force_norm, weight: 1.0e-2}
solver: {type: interior_point}
