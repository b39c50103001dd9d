# expect: 2:10: plugins: expected a list of shared-library paths
plugins: libfoo.so
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
