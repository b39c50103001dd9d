# expect: test:4:25: contacts[0] (foot).torsional_friction: must be ≥ 0
contacts:
  - name: foot
    torsional_friction: -0.01
    type: surface
    rectangle: [0.2, 0.1]
    position: [0, 0, 0]
    friction: 0.7
objectives:
  - {type: ankle_effort}
