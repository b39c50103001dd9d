# expect: test:6:
# expect: dds.transport: expected udp or shm, not 'tcp'
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
dds:
  transport: tcp
