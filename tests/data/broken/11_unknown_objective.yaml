# expect: objectives[0].type: unknown objective term 'torque'; available: ankle_effort, cop_margin, cop_tracking, force_norm, force_rate, joint_torque, wrench_tracking
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: torque}
