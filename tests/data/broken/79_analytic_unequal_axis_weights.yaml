# expect: 7:9: solver.type: solver 'analytic' cannot take this stack: analytic minimises ankle effort (equal axis weights) over both contacts and nothing else
contacts:
  - {name: a, type: surface, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: b, type: surface, position: [0, -0.1, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 0.08]}
objectives:
  - {type: ankle_effort, axis_weights: [1, 2, 1]}
solver: {type: analytic}
