# expect: 3:103: contacts[0] (foot).ramp_time: must be ≥ 0.000000, got -0.100000
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, ramp_time: -0.1}
objectives:
  - {type: force_norm}
