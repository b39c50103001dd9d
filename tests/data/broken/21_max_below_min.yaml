# expect: contacts[0] (hand).max_normal_force: must be ≥ min_normal_force
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5, min_normal_force: 50, max_normal_force: 10}
objectives:
  - {type: force_norm}
