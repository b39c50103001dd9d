# expect: objectives[1].name: duplicate term name 'force_norm'
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
  - {type: force_norm, weight: 2}
