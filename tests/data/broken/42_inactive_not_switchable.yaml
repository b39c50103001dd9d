# expect: 3:100: contacts[0] (foot).active: a contact that starts inactive must be switchable (switchable: true)
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, active: false}
objectives:
  - {type: force_norm}
