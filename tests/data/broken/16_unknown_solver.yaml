# expect: solver.type: unknown solver 'knitro'; available: analytic, interior_point, ipopt
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
solver: {type: knitro}
