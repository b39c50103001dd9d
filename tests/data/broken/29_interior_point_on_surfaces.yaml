# expect: test:7:9: solver.type: solver 'interior_point' cannot take this stack: interior_point solves convex programs of polygon and point contacts; surface contacts (Foot CoPs) make the wrench balance bilinear: use ipopt
contacts:
  - {name: left, type: surface, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right, type: surface, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort}
solver: {type: interior_point}
