# expect: 6:48: objectives[1].contacts: expected a list of names
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
  - {type: force_norm, name: second, contacts: foot}
