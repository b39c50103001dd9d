# expect: 2:11: wrenches: expected a CSV file path
wrenches: [a.csv, b.csv]
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
