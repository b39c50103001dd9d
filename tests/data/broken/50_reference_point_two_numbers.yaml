# expect: 2:18: reference_point: expected a list of 3 numbers
reference_point: [0, 0]
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
