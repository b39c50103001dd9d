# expect: 3:87: contacts[0] (foot).friction: expected a number
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0x24C}
objectives:
  - {type: force_norm}
