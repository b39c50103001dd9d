# expect: 5:40: objectives[0].axis_weights: expected weights ≥ 0, at least one of them > 0
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort, axis_weights: [1, -1, 1]}
