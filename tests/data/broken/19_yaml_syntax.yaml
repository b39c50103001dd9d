# expect: test:3:64: YAML syntax
contacts:
  - {name: hand, type: point, position: [0, 0, 1, friction: 0.5}
objectives:
  - {type: force_norm}
