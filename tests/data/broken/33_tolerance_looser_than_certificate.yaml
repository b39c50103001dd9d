# expect: test:6:
# expect: solver.tolerance: tolerance 0.0001 is looser than certify_tolerance 1e-07
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives: [{type: force_norm}]
solver: {type: interior_point, tolerance: 1e-4}
