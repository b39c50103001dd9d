# expect: contacts[0] (foot).vertices: vertex 3 [0.200000, 0.000000] repeats vertex 2
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], friction: 0.7, vertices: [[0, 0], [0.2, 0], [0.2, 0], [0, 0.1]]}
objectives:
  - {type: force_norm}
