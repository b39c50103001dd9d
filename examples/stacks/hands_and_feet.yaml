# Two feet on the floor and two hands resting on a table 0.35 m ahead, 0.9 m
# high. Hands are point contacts with a 150 N load limit; a small force-norm
# term keeps them from taking load they do not need to.
reference_point: [0, 0, 0]
contacts:
  - name: left_foot
    type: polygon
    position: [0.0, 0.1, 0.0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
  - name: right_foot
    type: polygon
    position: [0.0, -0.1, 0.0]
    rectangle: [0.22, 0.12]
    rectangle_center: [0.03, 0.0]
    friction: 0.7
    effort_point: [0.0, 0.0, 0.08]
  - name: left_hand
    type: point
    position: [0.35, 0.25, 0.9]
    friction: 0.5
    max_normal_force: 150
  - name: right_hand
    type: point
    position: [0.35, -0.25, 0.9]
    friction: 0.5
    max_normal_force: 150
objectives:
  - {type: ankle_effort, weight: 1.0}
  - {type: force_norm, weight: 1.0e-3, contacts: [left_hand, right_hand]}
solver: {type: interior_point}
wrenches: ../motions/reaching.csv
