# expect: 3:110: contacts[0] (foot).min_normal_force: must be ≥ 0.000000, got -10.000000
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, min_normal_force: -10}
objectives:
  - {type: force_norm}
