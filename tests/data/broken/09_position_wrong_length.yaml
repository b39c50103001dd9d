# expect: test:3:41: contacts[0] (hand).position: expected a list of 3 numbers
contacts:
  - {name: hand, type: point, position: [0, 0], friction: 0.5}
objectives:
  - {type: force_norm}
