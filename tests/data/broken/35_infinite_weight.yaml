# expect: test:5:
# expect: weight: must be finite
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives: [{type: force_norm, weight: -.inf}]
