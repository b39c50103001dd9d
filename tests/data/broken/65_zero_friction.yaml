# expect: 3:87: contacts[0] (foot).friction: must be > 0.000000, got 0.000000
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0}
objectives:
  - {type: force_norm}
