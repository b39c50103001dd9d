# expect: test:3:43: contacts[0].type: unknown contact model 'paw'; available: point, polygon
contacts:
  - {name: foot, position: [0,0,0], type: paw, friction: 0.7}
objectives:
  - {type: force_norm}
