# expect: test:7:15: contacts[0] (foot).vertices: vertices are clockwise
contacts:
  - name: foot
    type: polygon
    position: [0, 0, 0]
    friction: 0.7
    vertices: [[0, 0], [0, 0.1], [0.2, 0.1], [0.2, 0]]
objectives:
  - {type: force_norm}
