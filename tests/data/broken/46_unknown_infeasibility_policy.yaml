# expect: 6:25: infeasibility.policy: expected fail, hold_last or least_violation, not 'retry'
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
objectives:
  - {type: force_norm}
infeasibility: {policy: retry}
