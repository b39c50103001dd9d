# expect: test:6:1: solvr: unknown key
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
solvr: {type: ipopt}
