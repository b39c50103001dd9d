# expect: 3:113: contacts[0] (foot).effort_point[2]: 1e+300 is beyond ±1e+09 (N, m, s and weights; squared in the objective)
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, effort_point: [0, 0, 1e300]}
objectives:
  - {type: ankle_effort}
