# expect: test:4:
# expect: contacts[0] (hand).friction: must be finite
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: .inf}
objectives: [{type: force_norm}]
