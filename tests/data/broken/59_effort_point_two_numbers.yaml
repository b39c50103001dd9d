# expect: 3:106: contacts[0] (foot).effort_point: expected a list of 3 numbers
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0.08]}
objectives:
  - {type: force_norm}
