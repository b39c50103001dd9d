# expect: 3:64: contacts[0] (foot).vertices: vertices are clockwise (or collinear); list them counter-clockwise
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], vertices: [[0, 0], [0.1, 0], [0.2, 0]], friction: 0.7}
objectives:
  - {type: force_norm}
