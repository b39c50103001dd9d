# expect: 5:32: objectives[0].weight: expected a number
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm, weight: heavy}
