# The bundled humanoid on both feet with its right palm on a table: the hand is
# a point contact at the palm's centre (its frame's z = the table's normal),
# carrying up to 300 N. Ankle effort alone would lean every force on its
# friction limit to spare the ankles; a force-norm term over every contact
# keeps the shear where it is needed, and the feet's and the palm's friction (0.5, 0.3)
# stay well below the floor's and the table's, as a controller's margin would.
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
  - name: right_hand
    type: point
    link: right_hand
    offset: {position: [0, 0, -0.1]}
    friction: 0.3
    max_normal_force: 300
objectives:
  - {type: ankle_effort, weight: 1.0}
  - {type: force_norm, weight: 1.0e-2}
  - {type: force_norm, name: palm_force, weight: 0.1, contacts: [right_hand]}
solver: {type: interior_point}
