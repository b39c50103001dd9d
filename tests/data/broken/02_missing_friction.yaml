# expect: contacts[0] (foot).friction: missing
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1]}
objectives:
  - {type: force_norm}
