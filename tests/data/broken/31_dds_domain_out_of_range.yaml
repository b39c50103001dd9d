# expect: test:5:
# expect: dds.domain
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
dds: {domain: 300}
