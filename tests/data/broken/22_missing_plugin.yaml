# expect: plugins[0]: cannot load plugin library
plugins: [does/not/exist.so]
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: force_norm}
