# expect: objectives[0].r1: must be > 0
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: cop_margin, r1: -30}
