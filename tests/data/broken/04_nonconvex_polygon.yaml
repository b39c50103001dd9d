# expect: contacts[0] (foot).vertices: polygon is not convex at vertex 4
contacts:
  - name: foot
    type: polygon
    position: [0, 0, 0]
    friction: 0.7
    vertices: [[0, 0], [0.2, 0], [0.2, 0.1], [0.1, 0.03], [0, 0.1]]
objectives:
  - {type: force_norm}
