# expect: 3:108: contacts[0] (foot).friction_model: expected cone or pyramid, not 'prism'
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, friction_model: prism}
objectives:
  - {type: force_norm}
