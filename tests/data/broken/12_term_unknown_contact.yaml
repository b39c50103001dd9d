# expect: test:5:45: objectives[0].contacts: unknown contact 'tail'; contacts are: hand
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm, weight: 1, contacts: [tail]}
