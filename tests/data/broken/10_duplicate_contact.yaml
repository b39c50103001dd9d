# expect: contacts[1] (hand).name: duplicate contact name 'hand'
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
  - {name: hand, type: point, position: [0, 1, 1], friction: 0.5}
objectives:
  - {type: force_norm}
