# expect: 4:6: contacts[1].<<: YAML merge keys are not read: write the fields out
contacts:
  - &left {name: left, type: polygon, position: [0, 0.1, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {<<: *left, name: right, position: [0, -0.1, 0]}
objectives:
  - {type: force_norm}
