# expect: 3:8: contacts[0]: a key must be a plain name, not a list or a map
contacts:
  - {? [a, b] : 1, name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
