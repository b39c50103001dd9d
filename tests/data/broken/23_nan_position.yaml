# expect: contacts[0] (hand).position[2]: NaN is not allowed
contacts:
  - {name: hand, type: point, position: [0, 0, .nan], friction: 0.5}
objectives:
  - {type: force_norm}
