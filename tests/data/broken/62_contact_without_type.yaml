# expect: 3:5: contacts[0].type: missing contact model type
contacts:
  - {name: foot, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
