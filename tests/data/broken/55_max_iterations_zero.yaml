# expect: 6:48: solver.max_iterations: must be ≥ 1.000000, got 0.000000
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
solver: {type: interior_point, max_iterations: 0}
