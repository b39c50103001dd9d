# expect: 3:62: contacts[0] (foot).offset: `offset` needs `link`
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], offset: {position: [0, 0, 0]}, rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
