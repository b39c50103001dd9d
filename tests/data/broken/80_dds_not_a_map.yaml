# expect: 6:6: dds: expected a map of key: value
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
dds: 7
