# expect: 3:132: contacts[0] (foot).friction_model.facets: must be ≥ 3.000000, got 2.000000
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, friction_model: {type: pyramid, facets: 2}}
objectives:
  - {type: force_norm}
