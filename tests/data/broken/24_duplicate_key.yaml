# expect: contacts[0] (hand).friction: duplicate key
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5, friction: 0.7}
objectives:
  - {type: force_norm}
