# expect: contacts[0] (foot).vertices: a polygon needs at least 3 vertices
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], friction: 0.7, vertices: [[0, 0], [0.2, 0]]}
objectives:
  - {type: force_norm}
