# expect: test:7:1: a second YAML document (after ---): a config is one document
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives: [{type: force_norm}]
---
# a second stack pasted below the first
contacts: []
