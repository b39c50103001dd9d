# expect: 2:9: motion: a motion series needs `robot:` in the stack
motion: walk.csv
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
