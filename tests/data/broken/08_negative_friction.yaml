# expect: contacts[0] (hand).friction: must be > 0
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: -0.5}
objectives:
  - {type: force_norm}
