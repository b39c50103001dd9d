# expect: dds.partitoin: unknown key
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
dds: {partitoin: robot_a}
