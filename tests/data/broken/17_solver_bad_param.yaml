# expect: test:6:39: solver.max_iterations: expected an integer
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
solver: {type: ipopt, max_iterations: many}
