# expect: objectives[0].weight: must be ≥ 0
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm, weight: -1}
