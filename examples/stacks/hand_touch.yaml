# Contact switching: two feet on the floor, and a right hand that touches a
# table 0.35 m ahead, 0.9 m high, for one second of the series
# (hand_touch.csv's right_hand.active column). The hand's normal force ramps
# in and out over 0.2 s instead of stepping; while it is off it carries
# nothing, exactly. docs/switching.md.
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
  - name: right_hand
    type: point
    position: [0.35, -0.25, 0.9]
    friction: 0.5
    max_normal_force: 150
    ramp_time: 0.2
    active: false
objectives:
  - {type: ankle_effort, weight: 1.0}
  - {type: force_norm, weight: 1.0e-3, contacts: [right_hand]}
solver: {type: interior_point}
wrenches: ../motions/hand_touch.csv
