# expect: 7:9: solver.type: solver 'analytic' cannot take this stack: analytic takes two surface contacts with an effort_point (contact 'a' is not)
contacts:
  - {name: a, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: b, type: polygon, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort}
solver: {type: analytic}
