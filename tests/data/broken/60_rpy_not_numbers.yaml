# expect: 3:60: contacts[0] (foot).rpy[0]: expected a number
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rpy: [a, b, c], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
