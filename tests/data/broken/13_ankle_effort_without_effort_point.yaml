# expect: objectives[0].contacts: no contact has an effort_point
contacts:
  - {name: hand, type: point, position: [0, 0, 1], friction: 0.5}
objectives:
  - {type: ankle_effort}
