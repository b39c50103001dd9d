# expect: 3:129: contacts[0] (foot).friction_model.facets: only a pyramid has facets (type: pyramid)
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7, friction_model: {type: cone, facets: 8}}
objectives:
  - {type: force_norm}
