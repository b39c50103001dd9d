# expect: 3:140: contacts[0] (foot).rectangle_center: only with `rectangle`: `vertices` are already where they are
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], vertices: [[0.1, 0.05], [-0.1, 0.05], [-0.1, -0.05], [0.1, -0.05]], rectangle_center: [0.02, 0], friction: 0.7}
objectives:
  - {type: force_norm}
