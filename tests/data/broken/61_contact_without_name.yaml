# expect: 3:5: contacts[0].name: missing (required: unique contact name)
contacts:
  - {type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
