# expect: 3:87: contacts[0] (foot).friction: NaN is not allowed
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: .nan}
objectives:
  - {type: force_norm}
