# Two feet and a hand whose force the controller imposes (managed): the
# stack the corpus's imposed-force requests are sent to.
contacts:
  - {name: left_foot, type: polygon, position: [0, 0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: right_foot, type: polygon, position: [0, -0.1, 0], rectangle: [0.22, 0.12], friction: 0.7, effort_point: [0, 0, 0.08]}
  - {name: hand, type: point, position: [0.35, -0.25, 0.9], friction: 0.5, managed: true}
objectives: [{type: ankle_effort}]
