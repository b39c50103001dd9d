# expect: solver.tolerence: unknown key; expected one of: certify_tolerance, max_iterations, print_level, tolerance, type, warm_start
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
solver: {type: ipopt, tolerence: 1e-9}
