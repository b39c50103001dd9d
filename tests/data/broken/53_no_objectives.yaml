# expect: 4:13: objectives: expected a non-empty list of objective terms
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives: []
