# expect: objectives[0].type: unknown objective term 'torque'; available: ankle_effort, cop_margin, force_norm
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: torque}
